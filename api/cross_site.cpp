#include "api/cross_site.hpp"

#include <algorithm>
#include <cctype>

#include "api/error.hpp"

namespace repose::api {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Whether `port` is empty or all digits.
bool is_port(std::string_view port) {
  return std::all_of(port.begin(), port.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

std::string host_of(std::string_view host_header) {
  if (host_header.empty()) return {};
  if (host_header.front() == '[') {  // [v6]:port
    const auto close = host_header.find(']');
    if (close == std::string_view::npos) return {};
    const std::string_view rest = host_header.substr(close + 1);
    if (!rest.empty() && (rest.front() != ':' || !is_port(rest.substr(1)))) return {};
    return lower(host_header.substr(1, close - 1));
  }
  const auto colon = host_header.find(':');
  if (colon != std::string_view::npos && !is_port(host_header.substr(colon + 1))) return {};
  const std::string_view name = host_header.substr(0, colon);
  const bool plain = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '.' || c == '-' || c == '_';
  });
  return plain ? lower(name) : std::string{};
}

std::vector<std::string> loopback_host_names(const std::string& bound) {
  std::vector<std::string> names = {"127.0.0.1", "localhost", "::1"};
  if (std::find(names.begin(), names.end(), bound) == names.end()) names.push_back(bound);
  return names;
}

std::optional<Response> host_refusal(const Request& request,
                                     const std::vector<std::string>& allowed_hosts) {
  if (!allowed_hosts.empty()) {
    const std::string host = host_of(request.host);
    if (host.empty() ||
        std::find(allowed_hosts.begin(), allowed_hosts.end(), host) == allowed_hosts.end()) {
      std::string names;
      for (const std::string& h : allowed_hosts) names += (names.empty() ? "" : ", ") + h;
      return error_response(403, "host_not_allowed",
                            "Host '" + request.host + "' is not a name of this server (allowed: " +
                                names + "); a request must name it",
                            "Host");
    }
  }
  return std::nullopt;
}

std::optional<Response> cross_site_refusal(const Request& request,
                                           const std::vector<std::string>& allowed_hosts) {
  if (auto refused = host_refusal(request, allowed_hosts)) return refused;
  if (!request.origin.empty()) {
    const std::string origin = lower(request.origin);
    const std::string self = lower(request.host);
    if (self.empty() || (origin != "http://" + self && origin != "https://" + self)) {
      return error_response(403, "cross_origin",
                            "Origin '" + request.origin + "' is not this server's own (http://" +
                                request.host +
                                "); state-changing requests from pages on other origins are "
                                "refused",
                            "Origin");
    }
  }
  return std::nullopt;
}

std::optional<Response> media_type_refusal(const Request& request,
                                           const std::vector<Content>& accepted) {
  if (accepted.empty() || request.content_type.empty()) return std::nullopt;
  std::string type = lower(request.content_type.substr(0, request.content_type.find(';')));
  type.erase(0, type.find_first_not_of(" \t"));
  type.erase(type.find_last_not_of(" \t") + 1);
  std::string names;
  for (const Content& c : accepted) {
    if (lower(c.media_type) == type) return std::nullopt;
    names += (names.empty() ? "" : " or ") + c.media_type;
  }
  return error_response(415, "unsupported_media_type",
                        "Content-Type '" + request.content_type + "' is not accepted here; send " +
                            names + " (curl: -H 'Content-Type: " + accepted.front().media_type +
                            "')",
                        "Content-Type");
}

}  // namespace repose::api
