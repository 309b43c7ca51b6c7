#include "api/query.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "api/error.hpp"
#include "quantities/input_ranges.hpp"

namespace repose::api {
namespace {

// The bounds of one number, its ends open or closed.
struct Bounds {
  double min = -HUGE_VAL, max = HUGE_VAL;
  bool min_open = false, max_open = false;
};

Bounds bounds_of(const ParamDoc& p) {
  return {p.min.value_or(-HUGE_VAL), p.max.value_or(HUGE_VAL), p.min_open, p.max_open};
}

void check_range(const std::string& field, double value, const Bounds& b) {
  const bool ok = std::isfinite(value) && (b.min_open ? value > b.min : value >= b.min) &&
                  (b.max_open ? value < b.max : value <= b.max);
  if (!ok) {
    throw ApiError(422, "out_of_range",
                   quantities::out_of_range_message(
                       field, quantities::number_text(value),
                       quantities::range_text(b.min, b.max, b.min_open, b.max_open)),
                   field);
  }
}

ApiError integer_out_of_range(const std::string& field, std::int64_t value, std::int64_t min,
                              std::int64_t max) {
  return ApiError(422, "out_of_range",
                  quantities::out_of_range_message(field, std::to_string(value),
                                                   quantities::range_text(min, max)),
                  field);
}

std::optional<double> parse_number(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<double> query_number(const Request& request, const std::string& name,
                                   const Bounds& b) {
  auto it = request.query.find(name);
  if (it == request.query.end()) return std::nullopt;
  auto value = parse_number(it->second);
  if (!value) throw ApiError(400, "bad_request", name + " must be a number", name);
  check_range(name, *value, b);
  return value;
}

std::optional<double> json_number(const nlohmann::json& object, const std::string& name,
                                  const Bounds& b, const std::string& where) {
  auto it = object.find(name);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) {
    throw ApiError(400, "bad_request", where + name + " must be a number", where + name);
  }
  const double value = it->get<double>();
  check_range(where + name, value, b);
  return value;
}

}  // namespace

std::optional<double> query_optional_double(const Request& request, const std::string& name,
                                            double min, double max) {
  return query_number(request, name, {min, max});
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
  if (value < min || value > max) throw integer_out_of_range(name, value, min, max);
  return value;
}

void check_query_names(const Request& request, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : request.query) {
    if (!allowed.count(key)) {
      throw ApiError(400, "unknown_field", "unknown query parameter " + key, key);
    }
  }
}

namespace {

std::int64_t int_bound(const std::optional<double>& v, double fallback) {
  return static_cast<std::int64_t>(v.value_or(fallback));
}

bool allowed(const ParamDoc& p, const std::string& value) {
  if (p.values.empty()) return true;
  for (const auto& v : p.values)
    if (v == value) return true;
  return false;
}

ApiError not_allowed(const ParamDoc& p, const std::string& field) {
  return ApiError(422, "out_of_range", field + " must be " + one_of_text(p.values), field);
}

}  // namespace

std::optional<double> param_optional_double(const Request& request, const ParamDoc& p) {
  return query_number(request, p.name, bounds_of(p));
}

double param_double(const Request& request, const ParamDoc& p) {
  auto value = query_number(request, p.name, bounds_of(p));
  if (!value) throw ApiError(400, "bad_request", "missing query parameter " + p.name, p.name);
  return *value;
}

std::optional<std::int64_t> param_optional_int(const Request& request, const ParamDoc& p) {
  if (!request.query.count(p.name)) return std::nullopt;
  return query_int(request, p.name, 0, int_bound(p.min, -kMaxParamInteger),
                   int_bound(p.max, kMaxParamInteger));
}

std::int64_t param_int(const Request& request, const ParamDoc& p) {
  return param_optional_int(request, p).value_or(p.fallback.get<std::int64_t>());
}

std::optional<std::string> param_string(const Request& request, const ParamDoc& p) {
  auto it = request.query.find(p.name);
  if (it == request.query.end()) {
    if (p.required) throw ApiError(400, "bad_request", "missing query parameter " + p.name, p.name);
    return std::nullopt;
  }
  if (!allowed(p, it->second)) throw not_allowed(p, p.name);
  return it->second;
}

bool param_bool(const Request& request, const ParamDoc& p) {
  auto it = request.query.find(p.name);
  if (it == request.query.end()) return p.fallback.get<bool>();
  if (it->second != "true" && it->second != "false") {
    throw ApiError(400, "bad_request", p.name + " must be true or false", p.name);
  }
  return it->second == "true";
}

void check_query_params(const Request& request, const std::vector<ParamDoc>& params,
                        const std::vector<std::string>& extra) {
  // Every request's path: compare in place; only a request with an unknown name builds the set.
  const auto known = [&](const std::string& key) {
    for (const ParamDoc& p : params)
      if (p.type != ParamType::kNumberMap && p.name == key) return true;
    for (const std::string& name : extra)
      if (name == key) return true;
    return false;
  };
  bool all_known = true;
  for (const auto& [key, value] : request.query) all_known = all_known && known(key);
  if (all_known) return;
  std::set<std::string> names(extra.begin(), extra.end());
  for (const ParamDoc& p : params)
    if (p.type != ParamType::kNumberMap) names.insert(p.name);  // its keys come in `extra`
  check_query_names(request, names);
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
  return json_number(object, name, {min, max}, where);
}

double json_double(const nlohmann::json& object, const std::string& name, double min, double max,
                   const std::string& where) {
  auto value = json_optional_double(object, name, min, max, where);
  if (!value) throw ApiError(400, "bad_request", "missing field " + where + name, where + name);
  return *value;
}

std::optional<std::int64_t> json_optional_int(const nlohmann::json& object, const std::string& name,
                                              std::int64_t min, std::int64_t max,
                                              const std::string& where) {
  auto it = object.find(name);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (!it->is_number_integer()) {
    throw ApiError(400, "bad_request", where + name + " must be an integer", where + name);
  }
  // Unsigned values past INT64_MAX are clamped to it (and so refused by any smaller max).
  const std::int64_t value =
      it->is_number_unsigned()
          ? static_cast<std::int64_t>(std::min<std::uint64_t>(
                it->get<std::uint64_t>(), static_cast<std::uint64_t>(INT64_MAX)))
          : it->get<std::int64_t>();
  if (value < min || value > max) throw integer_out_of_range(where + name, value, min, max);
  return value;
}

double json_double(const nlohmann::json& object, const ParamDoc& p, const std::string& where) {
  auto value = json_number(object, p.name, bounds_of(p), where);
  if (!value) throw ApiError(400, "bad_request", "missing field " + where + p.name, where + p.name);
  return *value;
}

std::optional<double> json_optional_double(const nlohmann::json& object, const ParamDoc& p,
                                           const std::string& where) {
  return json_number(object, p.name, bounds_of(p), where);
}

std::optional<std::int64_t> json_optional_int(const nlohmann::json& object, const ParamDoc& p,
                                              const std::string& where) {
  return json_optional_int(object, p.name, int_bound(p.min, -kMaxParamInteger),
                           int_bound(p.max, kMaxParamInteger), where);
}

std::optional<std::string> json_optional_string(const nlohmann::json& object, const ParamDoc& p,
                                                const std::string& where) {
  const std::string field = where + p.name;
  auto it = object.find(p.name);
  if (it == object.end()) {
    if (p.required) throw ApiError(400, "bad_request", "missing field " + field, field);
    return std::nullopt;
  }
  if (!it->is_string()) throw ApiError(400, "bad_request", field + " must be a string", field);
  const std::string value = it->get<std::string>();
  if (!allowed(p, value)) throw not_allowed(p, field);
  return value;
}

bool json_bool(const nlohmann::json& object, const ParamDoc& p, const std::string& where) {
  const std::string field = where + p.name;
  auto it = object.find(p.name);
  if (it == object.end()) return p.fallback.get<bool>();
  if (!it->is_boolean())
    throw ApiError(400, "bad_request", field + " must be true or false", field);
  return it->get<bool>();
}

std::string checked_label(const std::string& value, const std::string& field) {
  const bool ok =
      !value.empty() && value.size() <= 64 && std::all_of(value.begin(), value.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '.' || c == '_' || c == '-';
      });
  if (!ok) {
    throw ApiError(422, "out_of_range",
                   field + " must be 1 to 64 characters from A-Z a-z 0-9 . _ -", field);
  }
  return value;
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
