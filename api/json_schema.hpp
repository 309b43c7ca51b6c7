// Small builders for the JSON Schemas (2020-12, as OpenAPI 3.1 uses) of request and response
// bodies, so each schema reads like the JSON it describes. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace repose::api::schema {

using Json = nlohmann::json;

Json ref(const std::string& name);  // {"$ref": "#/components/schemas/<name>"}
Json number(const std::string& description = {});
Json integer(const std::string& description = {});
Json string(const std::string& description = {});
Json boolean(const std::string& description = {});
Json timestamp(const std::string& description = {});  // ISO-8601 UTC text (date-time)
Json one_of_strings(const std::vector<std::string>& values, const std::string& description = {});
Json nullable(Json s);  // s or null
Json array(Json items, const std::string& description = {});
Json pair(Json item, const std::string& description);  // [lo, hi]

// An object with exactly these properties, each required unless named in `optional`.
Json object(const std::vector<std::pair<std::string, Json>>& properties,
            const std::vector<std::string>& optional = {});
// An object with keys chosen at run time, each value matching `values`.
Json map_of(Json values, const std::string& description = {});
// s with a description set.
Json described(Json s, const std::string& description);

}  // namespace repose::api::schema
