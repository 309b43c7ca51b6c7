#include "api/query.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "api/error.hpp"

namespace repose::api {
namespace {

std::string range_text(double min, double max) {
  std::ostringstream out;
  out << "[" << min << ", " << max << "]";
  return out.str();
}

void check_range(const std::string& field, double value, double min, double max) {
  if (!std::isfinite(value) || value < min || value > max) {
    throw ApiError(422, "out_of_range", field + " must be in " + range_text(min, max), field);
  }
}

std::optional<double> parse_number(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<double> query_optional_double(const Request& request, const std::string& name,
                                            double min, double max) {
  auto it = request.query.find(name);
  if (it == request.query.end()) return std::nullopt;
  auto value = parse_number(it->second);
  if (!value) throw ApiError(400, "bad_request", name + " must be a number", name);
  check_range(name, *value, min, max);
  return value;
}

double query_double(const Request& request, const std::string& name, double min, double max) {
  auto value = query_optional_double(request, name, min, max);
  if (!value) throw ApiError(400, "bad_request", "missing query parameter " + name, name);
  return *value;
}

std::int64_t query_int(const Request& request, const std::string& name, std::int64_t fallback,
                       std::int64_t min, std::int64_t max) {
  auto it = request.query.find(name);
  if (it == request.query.end()) return fallback;
  std::int64_t value = 0;
  const std::string& text = it->second;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
    throw ApiError(400, "bad_request", name + " must be an integer", name);
  }
  if (value < min || value > max) {
    throw ApiError(422, "out_of_range",
                   name + " must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
                   name);
  }
  return value;
}

void check_query_names(const Request& request, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : request.query) {
    if (!allowed.count(key)) {
      throw ApiError(400, "unknown_field", "unknown query parameter " + key, key);
    }
  }
}

nlohmann::json parse_json_object(const std::string& body) {
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) throw ApiError(400, "bad_json", "the body is not valid JSON");
  if (!j.is_object()) throw ApiError(400, "bad_json", "the body must be a JSON object");
  return j;
}

void check_keys(const nlohmann::json& object, const std::set<std::string>& allowed,
                const std::string& where) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!allowed.count(it.key())) {
      throw ApiError(400, "unknown_field", "unknown field " + where + it.key(), where + it.key());
    }
  }
}

std::optional<double> json_optional_double(const nlohmann::json& object, const std::string& name,
                                           double min, double max, const std::string& where) {
  auto it = object.find(name);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) {
    throw ApiError(400, "bad_request", where + name + " must be a number", where + name);
  }
  const double value = it->get<double>();
  check_range(where + name, value, min, max);
  return value;
}

double json_double(const nlohmann::json& object, const std::string& name, double min, double max,
                   const std::string& where) {
  auto value = json_optional_double(object, name, min, max, where);
  if (!value) throw ApiError(400, "bad_request", "missing field " + where + name, where + name);
  return *value;
}

std::int64_t path_id(const Request& request) {
  auto it = request.path_params.find("id");
  const std::string text = it == request.path_params.end() ? std::string() : it->second;
  std::int64_t value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty() || value <= 0) {
    throw ApiError(404, "not_found", "no resource with id '" + text + "'", "id");
  }
  return value;
}

}  // namespace repose::api
