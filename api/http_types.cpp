#include "api/http_types.hpp"

#include "text/utf8.hpp"

namespace repose::api {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// %-decodes `in`. `plus_is_space`: '+' stands for a space, as in a query (form encoding); in a
// path it is a plain '+' (RFC 3986).
bool decode(std::string_view in, std::string* out, bool plus_is_space) {
  out->clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '+' && plus_is_space) {
      *out += ' ';
    } else if (in[i] == '%') {
      if (i + 2 >= in.size()) return false;
      const int hi = hex_value(in[i + 1]);
      const int lo = hex_value(in[i + 2]);
      if (hi < 0 || lo < 0) return false;
      *out += static_cast<char>(hi * 16 + lo);
      i += 2;
    } else {
      *out += in[i];
    }
  }
  return text::is_valid_utf8(*out);
}

}  // namespace

bool parse_target(std::string_view target, Request* request) {
  if (target.empty() || target[0] != '/') return false;
  const std::size_t q = target.find('?');
  if (!decode(target.substr(0, q), &request->path, false)) return false;
  request->query.clear();
  if (q == std::string_view::npos) return true;
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view{} : rest.substr(amp + 1);
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    std::string key, value;
    if (!decode(pair.substr(0, eq), &key, true)) return false;
    if (eq != std::string_view::npos && !decode(pair.substr(eq + 1), &value, true)) return false;
    request->query[key] = value;
  }
  return true;
}

}  // namespace repose::api
