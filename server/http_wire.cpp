#include "server/http_wire.hpp"

#include <boost/beast/http/status.hpp>

#include <charconv>

namespace repose::server {
namespace {

void header(std::string* out, std::string_view name, std::string_view value) {
  out->append(name).append(": ").append(value).append("\r\n");
}

}  // namespace

std::string wire_response(const api::Response& r, unsigned version, bool keep_alive, bool head) {
  std::string out = wire_header(r, version, keep_alive);
  if (!head) out.append(r.body);
  return out;
}

std::string wire_header(const api::Response& r, unsigned version, bool keep_alive) {
  namespace http = boost::beast::http;
  const auto reason = http::obsolete_reason(static_cast<http::status>(r.status));
  std::string out;
  out.reserve(256 + r.etag.size() + r.location.size() + r.allow.size() +
              (r.body.size() <= kInlineBodyBytes ? r.body.size() : 0));
  out.append(version == 10 ? "HTTP/1.0 " : "HTTP/1.1 ");
  char number[24];
  out.append(number, std::to_chars(number, number + sizeof number, r.status).ptr);
  out.append(" ").append(reason.data(), reason.size()).append("\r\n");
  header(&out, "Server", "repose");
  header(&out, "Content-Type", r.content_type);
  header(&out, "X-Content-Type-Options", "nosniff");  // a JSON or CSV answer is never run as a page
  if (!r.etag.empty()) header(&out, "ETag", r.etag);
  if (!r.cache_control.empty()) header(&out, "Cache-Control", r.cache_control);
  if (!r.location.empty()) header(&out, "Location", r.location);
  if (!r.allow.empty()) header(&out, "Allow", r.allow);
  if (version == 10 && keep_alive) header(&out, "Connection", "keep-alive");
  if (version != 10 && !keep_alive) header(&out, "Connection", "close");
  const char* end = std::to_chars(number, number + sizeof number, r.body.size()).ptr;
  header(&out, "Content-Length", std::string_view(number, static_cast<std::size_t>(end - number)));
  out.append("\r\n");
  return out;
}

}  // namespace repose::server
