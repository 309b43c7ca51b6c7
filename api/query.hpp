// Typed, range-checked access to query parameters and JSON body fields. Each getter throws
// ApiError naming the field: 400 when missing or not a number, 422 when outside [min, max].
// The param_* and ParamDoc overloads take the facts from the ParamDoc the OpenAPI document is
// generated from. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "api/http_types.hpp"
#include "api/json_body.hpp"  // parse_json_object: the body whose fields the getters read
#include "api/param_doc.hpp"

namespace repose::api {

double query_double(const Request& request, const std::string& name, double min, double max);
std::optional<double> query_optional_double(const Request& request, const std::string& name,
                                            double min, double max);
std::int64_t query_int(const Request& request, const std::string& name, std::int64_t fallback,
                       std::int64_t min, std::int64_t max);
// Rejects (400) any query parameter not in `allowed`.
void check_query_names(const Request& request, const std::set<std::string>& allowed);

// Query parameters read through their ParamDoc, with the errors of the getters above; strings
// outside p.values are 422, booleans are "true" or "false" (400 otherwise).
double param_double(const Request& request, const ParamDoc& p);  // missing: 400
std::optional<double> param_optional_double(const Request& request, const ParamDoc& p);
std::int64_t param_int(const Request& request, const ParamDoc& p);  // missing: p.fallback
std::optional<std::int64_t> param_optional_int(const Request& request, const ParamDoc& p);
std::optional<std::string> param_string(const Request& request, const ParamDoc& p);
bool param_bool(const Request& request, const ParamDoc& p);  // missing: p.fallback
// Rejects (400) any query parameter that is neither one of `params` nor in `extra` (the names a
// kNumberMap parameter allows are run-time facts, so they come in `extra`).
void check_query_params(const Request& request, const std::vector<ParamDoc>& params,
                        const std::vector<std::string>& extra = {});

// Rejects (400) any key of `object` not in `allowed`; `where` prefixes the field name.
void check_keys(const nlohmann::json& object, const std::set<std::string>& allowed,
                const std::string& where = {});
double json_double(const nlohmann::json& object, const std::string& name, double min, double max,
                   const std::string& where = {});
std::optional<double> json_optional_double(const nlohmann::json& object, const std::string& name,
                                           double min, double max, const std::string& where = {});

// An integer field in [min, max] (400 when present but not an integer, e.g. 1.5).
std::optional<std::int64_t> json_optional_int(const nlohmann::json& object, const std::string& name,
                                              std::int64_t min, std::int64_t max,
                                              const std::string& where = {});

// JSON body fields read through their ParamDoc (name, bounds, allowed strings), as above; a
// string field that is not a string is 400, one outside p.values 422.
double json_double(const nlohmann::json& object, const ParamDoc& p, const std::string& where = {});
std::optional<double> json_optional_double(const nlohmann::json& object, const ParamDoc& p,
                                           const std::string& where = {});
std::optional<std::int64_t> json_optional_int(const nlohmann::json& object, const ParamDoc& p,
                                              const std::string& where = {});
std::optional<std::string> json_optional_string(const nlohmann::json& object, const ParamDoc& p,
                                                const std::string& where = {});
// A boolean field (400 when present but not true or false); missing: p.fallback.
bool json_bool(const nlohmann::json& object, const ParamDoc& p, const std::string& where = {});

// A name the service stores and echoes (dataset name, import source tag): 1 to 64 characters
// from [A-Za-z0-9._-]; 422 naming `field` otherwise. kLabelPattern is the same rule, documented.
std::string checked_label(const std::string& value, const std::string& field);
inline constexpr const char* kLabelPattern = "^[A-Za-z0-9._-]{1,64}$";

// The id path parameter as a positive integer (404 when it is not one: no such resource).
std::int64_t path_id(const Request& request);

}  // namespace repose::api
