// ParamDoc: one query parameter or JSON body field with the facts that both validate it and
// document it (JSON type, required, range and whether its ends are open, allowed strings,
// default). Handlers read values through a ParamDoc (api/query.hpp's param_* and json_* readers)
// and the OpenAPI document writes param_schema() of the same ParamDoc, so the contract cannot
// drift from what is checked. Ranges of physical quantities come from quantities/input_ranges.hpp.
// Units are the field's own (named in its name: `_m`, `_deg`, `rpm`). Plain values; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quantities/input_ranges.hpp"

namespace repose::api {

// The largest integer bound a ParamDoc holds (2^53: exact as a double and in any JSON reader).
inline constexpr double kMaxParamInteger = 9007199254740992.0;

enum class ParamType {
  kNumber,     // a finite number in [min, max]
  kInteger,    // an integer in [min, max] (bounds within +-kMaxParamInteger)
  kString,     // any string, or one of `values` when that is not empty
  kBoolean,    // true or false
  kNumberMap,  // query only: number parameters named at run time (a model's covariates), each
               // in [min, max]; documented as one exploded object parameter
};

struct ParamDoc {
  std::string name{};
  ParamType type = ParamType::kString;
  bool required = false;
  std::string description{};
  std::optional<double> min{}, max{};  // inclusive bounds of numbers, integers and map values
  std::vector<std::string> values{};   // the allowed strings; empty: any
  nlohmann::json fallback{};           // the value used when absent (null: none)
  std::string pattern{};               // documented ECMA-262 pattern of a checked string, or ""
  bool min_open = false, max_open = false;  // a number's bound itself is not allowed
};

// A number parameter or field carrying a quantity of quantities/input_ranges.hpp: its name,
// range and ends, and the quantity's words unless `description` is given.
ParamDoc quantity_param(const quantities::InputRange& q, bool required = true,
                        const std::string& description = {});

// The paging parameters of a list route: `limit` in [1, max_page] (default `default_page`) and
// `offset` >= 0, the number of `what` to skip (e.g. "jobs to skip (newest first)").
ParamDoc page_limit_param(std::int64_t max_page, std::int64_t default_page);
ParamDoc page_offset_param(const std::string& what);

// The JSON Schema (2020-12, as OpenAPI 3.1 uses) of the parameter's value, with its description.
nlohmann::json param_schema(const ParamDoc& p);

// An object schema whose properties are `fields` (required ones listed), no other keys allowed.
nlohmann::json fields_schema(const std::vector<ParamDoc>& fields);

// How error messages list allowed strings: "a or b", "one of a, b, c".
std::string one_of_text(const std::vector<std::string>& values);

}  // namespace repose::api
