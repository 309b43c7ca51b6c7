#include "api/json_schema.hpp"

#include <algorithm>

namespace repose::api::schema {
namespace {

Json typed(const char* type, const std::string& description) {
  return described({{"type", type}}, description);
}

}  // namespace

Json described(Json s, const std::string& description) {
  if (!description.empty()) s["description"] = description;
  return s;
}

Json ref(const std::string& name) {
  return {{"$ref", "#/components/schemas/" + name}};
}

Json number(const std::string& description) {
  return typed("number", description);
}

Json integer(const std::string& description) {
  return typed("integer", description);
}

Json string(const std::string& description) {
  return typed("string", description);
}

Json boolean(const std::string& description) {
  return typed("boolean", description);
}

Json timestamp(const std::string& description) {
  Json s = typed("string", description);
  s["format"] = "date-time";
  return s;
}

Json one_of_strings(const std::vector<std::string>& values, const std::string& description) {
  Json s = typed("string", description);
  s["enum"] = values;
  return s;
}

Json nullable(Json s) {
  if (s.contains("type") && s["type"].is_string()) {
    s["type"] = Json::array({s["type"], "null"});
    if (s.contains("enum")) s["enum"].push_back(nullptr);
    return s;
  }
  return {{"anyOf", Json::array({s, {{"type", "null"}}})}};
}

Json array(Json items, const std::string& description) {
  return described({{"type", "array"}, {"items", std::move(items)}}, description);
}

Json pair(Json item, const std::string& description) {
  Json s = array(std::move(item), description);
  s["minItems"] = 2;
  s["maxItems"] = 2;
  return s;
}

Json object(const std::vector<std::pair<std::string, Json>>& properties,
            const std::vector<std::string>& optional) {
  Json props = Json::object();
  Json required = Json::array();
  for (const auto& [name, s] : properties) {
    props[name] = s;
    if (std::find(optional.begin(), optional.end(), name) == optional.end())
      required.push_back(name);
  }
  Json s = {{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  return s;
}

Json map_of(Json values, const std::string& description) {
  return described({{"type", "object"}, {"additionalProperties", std::move(values)}}, description);
}

}  // namespace repose::api::schema
