#include "api/predict_cache.hpp"

#include <array>
#include <functional>

#include "api/etag.hpp"

namespace repose::api {
namespace {

constexpr std::size_t kSlots = 256;

struct Entry {
  std::shared_ptr<const service::ActiveModel> model;  // null: empty slot
  std::string key;
  std::string body;
  std::string etag;
};

std::array<Entry, kSlots>& this_threads_cache() {
  thread_local std::array<Entry, kSlots> cache;
  return cache;
}

Entry& slot_of(const std::string& key) {
  return this_threads_cache()[std::hash<std::string>{}(key) % kSlots];
}

}  // namespace

std::string normalized_query(const Request& request) {
  std::string key;
  key.reserve(96);
  for (const auto& [name, value] : request.query) {
    key.append(name).push_back('=');
    key.append(value).push_back('&');
  }
  return key;
}

std::optional<Response> cached_prediction(
    const std::string& key, const std::shared_ptr<const service::ActiveModel>& model) {
  const Entry& e = slot_of(key);
  if (!e.model || e.model != model || e.key != key) return std::nullopt;
  Response r;
  r.body = e.body;
  r.etag = e.etag;
  return r;
}

void remember_prediction(std::string key, std::shared_ptr<const service::ActiveModel> model,
                         const Response& answer) {
  if (answer.status != 200) return;
  Entry& e = slot_of(key);
  e.model = std::move(model);
  e.key = std::move(key);
  e.body = answer.body;
  e.etag = body_etag(answer.content_type, answer.body);
}

}  // namespace repose::api
