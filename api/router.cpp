#include "api/router.hpp"

#include <array>
#include <cctype>
#include <atomic>
#include <exception>
#include <stdexcept>

#include "api/cross_site.hpp"
#include "api/error.hpp"
#include "api/etag.hpp"
#include "api/service_error.hpp"
#include "api/storage_errors.hpp"

namespace repose::api {
namespace {

// The segments of a path after its leading '/' ("/v1/jobs/" has three, the last empty), as views
// into it. A path with more segments than any route could have matches none (too_long).
constexpr std::size_t kMaxSegments = 16;
struct PathParts {
  std::array<std::string_view, kMaxSegments> part;
  std::size_t n = 0;
  bool too_long = false;
};

PathParts split_path(std::string_view path) {
  PathParts out;
  std::size_t start = 1;
  while (start <= path.size()) {
    std::size_t slash = path.find('/', start);
    if (slash == std::string_view::npos) slash = path.size();
    if (out.n == kMaxSegments) {
      out.too_long = true;
      return out;
    }
    out.part[out.n++] = path.substr(start, slash - start);
    start = slash + 1;
  }
  return out;
}

PathPattern compile(std::string_view pattern) {
  const PathParts parts = split_path(pattern);
  if (parts.too_long) throw std::invalid_argument("route pattern has too many segments");
  PathPattern out;
  for (std::size_t i = 0; i < parts.n; ++i) {
    const std::string_view s = parts.part[i];
    const bool param = s.size() > 2 && s.front() == '{' && s.back() == '}';
    out.segments.emplace_back(param ? s.substr(1, s.size() - 2) : s);
    out.parameter.push_back(param);
  }
  return out;
}

bool matches(const PathPattern& want, const PathParts& have) {
  if (have.too_long || want.segments.size() != have.n) return false;
  for (std::size_t i = 0; i < have.n; ++i) {
    if (want.parameter[i] ? have.part[i].empty() : want.segments[i] != have.part[i]) return false;
  }
  return true;
}

std::map<std::string, std::string> params_of(const PathPattern& want, const PathParts& have) {
  std::map<std::string, std::string> found;
  for (std::size_t i = 0; i < have.n; ++i)
    if (want.parameter[i]) found[want.segments[i]] = std::string(have.part[i]);
  return found;
}

bool equal_constant_time(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

// Tags a GET's 200 answer, asks caches to check back before reusing it, and turns it into a 304
// without a body when the client already holds that tag.
void revalidate(const Request& request, Response& response) {
  if (response.etag.empty()) response.etag = body_etag(response.content_type, response.body);
  if (response.cache_control.empty()) response.cache_control = "no-cache";
  if (!request.if_none_match.empty() && etag_matches(request.if_none_match, response.etag)) {
    response.status = 304;
    response.body.clear();
  }
}

}  // namespace

void Router::add(Route route) {
  patterns_.push_back(compile(route.pattern));
  routes_.push_back(std::move(route));
}

std::size_t Router::body_limit(std::string_view method, std::string_view target,
                               std::string_view content_type,
                               std::size_t fallback) const noexcept {
  const PathParts path = split_path(target.substr(0, target.find('?')));
  std::string_view type = content_type.substr(0, content_type.find(';'));
  while (!type.empty() && (type.front() == ' ' || type.front() == '\t')) type.remove_prefix(1);
  while (!type.empty() && (type.back() == ' ' || type.back() == '\t')) type.remove_suffix(1);
  const auto same = [](std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(a[i])) !=
          std::tolower(static_cast<unsigned char>(b[i])))
        return false;
    return true;
  };
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Route& route = routes_[i];
    if (route.method != method || !matches(patterns_[i], path)) continue;
    for (const Content& c : route.doc.body) {
      if (type.empty() || same(c.media_type, type))
        return c.max_body_bytes ? c.max_body_bytes : fallback;
    }
    return fallback;
  }
  return fallback;
}

const Route* Router::long_running_route(const Request& request) const noexcept try {
  const PathParts path = split_path(request.path);
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Route& route = routes_[i];
    if (route.method == request.method && matches(patterns_[i], path))
      return route.long_running ? &route : nullptr;
  }
  return nullptr;
} catch (...) {
  return nullptr;  // dispatch() then answers on the io thread, with its own error handling
}

Response Router::internal_error(const std::string& route, const std::string& detail) const {
  static std::atomic<std::uint64_t> next_reference{1};
  const std::uint64_t ref = next_reference.fetch_add(1);
  if (error_log_)
    error_log_("internal error #" + std::to_string(ref) + " in " + route + ": " + detail);
  return error_response(500, "internal",
                        "internal error #" + std::to_string(ref) + " (details in the server log)");
}

Response Router::dispatch(Request& request, std::string* pattern) const noexcept try {
  if (pattern) *pattern = "unmatched";
  const Route* found = nullptr;
  bool path_known = false;
  std::string allowed;
  const PathParts path = split_path(request.path);
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Route& route = routes_[i];
    if (!matches(patterns_[i], path)) continue;
    path_known = true;
    allowed += (allowed.empty() ? "" : ", ") + route.method;
    if (route.method == request.method) {
      found = &route;
      request.path_params = params_of(patterns_[i], path);
      break;
    }
  }
  if (!found) {
    if (path_known) {
      Response refused = error_response(
          405, "method_not_allowed",
          request.method + " is not allowed on " + request.path + " (allowed: " + allowed + ")");
      refused.allow = allowed;
      return refused;
    }
    return error_response(404, "not_found", "no route " + request.path);
  }
  if (pattern) *pattern = found->pattern;
  if (found->mutating && !token_.empty() &&
      !equal_constant_time(request.authorization, "Bearer " + token_)) {
    return error_response(
        401, "unauthorized",
        "this server requires 'Authorization: Bearer <token>' on " + found->method + " requests");
  }
  if (found->mutating) {
    if (auto refused = cross_site_refusal(request, allowed_hosts_)) return std::move(*refused);
  } else if (auto refused = host_refusal(request, allowed_hosts_)) {
    return std::move(*refused);
  }
  if (auto refused = media_type_refusal(request, found->doc.body)) return std::move(*refused);
  // Named in error reports only: not built on the way of a good answer.
  const auto route = [found] { return found->method + " " + found->pattern; };
  try {
    Response response = found->handler(request);
    if (request.method == "GET" && response.status == 200 && !response.wait_until)
      revalidate(request, response);
    return response;
  } catch (const ApiError& e) {
    return error_response(e);
  } catch (const service::Error& e) {
    return error_response(api_error(e));
  } catch (const service::StorageError& e) {
    if (auto answer = storage_error_response(e, route(), error_log_)) return std::move(*answer);
    return internal_error(route(), e.what());
  } catch (const std::exception& e) {
    return internal_error(route(), e.what());
  } catch (...) {
    return internal_error(route(), "unknown exception");
  }
} catch (...) {
  // Only reachable when building an answer itself fails (e.g. out of memory).
  Response r;
  r.status = 500;
  r.body = R"({"error":{"code":"internal","message":"internal error","field":null}})";
  return r;
}

}  // namespace repose::api
