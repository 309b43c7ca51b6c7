#include "api/param_doc.hpp"

#include <cstdint>

namespace repose::api {
namespace {

nlohmann::json bound(ParamType type, double v) {
  if (type == ParamType::kInteger) return static_cast<std::int64_t>(v);
  return v;
}

nlohmann::json scalar_schema(const ParamDoc& p, ParamType type) {
  nlohmann::json s = nlohmann::json::object();
  switch (type) {
    case ParamType::kNumber:
    case ParamType::kNumberMap:
      s["type"] = "number";
      break;
    case ParamType::kInteger:
      s["type"] = "integer";
      break;
    case ParamType::kString:
      s["type"] = "string";
      if (!p.values.empty()) s["enum"] = p.values;
      if (!p.pattern.empty()) s["pattern"] = p.pattern;
      break;
    case ParamType::kBoolean:
      s["type"] = "boolean";
      break;
  }
  if (p.min) s[p.min_open ? "exclusiveMinimum" : "minimum"] = bound(type, *p.min);
  if (p.max) s[p.max_open ? "exclusiveMaximum" : "maximum"] = bound(type, *p.max);
  return s;
}

}  // namespace

nlohmann::json param_schema(const ParamDoc& p) {
  nlohmann::json s;
  if (p.type == ParamType::kNumberMap) {
    s = {{"type", "object"}, {"additionalProperties", scalar_schema(p, ParamType::kNumber)}};
  } else {
    s = scalar_schema(p, p.type);
  }
  if (!p.fallback.is_null()) s["default"] = p.fallback;
  if (!p.description.empty()) s["description"] = p.description;
  return s;
}

nlohmann::json fields_schema(const std::vector<ParamDoc>& fields) {
  nlohmann::json properties = nlohmann::json::object();
  nlohmann::json required = nlohmann::json::array();
  for (const ParamDoc& f : fields) {
    properties[f.name] = param_schema(f);
    if (f.required) required.push_back(f.name);
  }
  nlohmann::json s = {
      {"type", "object"}, {"properties", properties}, {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  return s;
}

std::string one_of_text(const std::vector<std::string>& values) {
  if (values.size() == 2) return values[0] + " or " + values[1];
  std::string out = "one of ";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + values[i];
  return out;
}

ParamDoc quantity_param(const quantities::InputRange& q, bool required,
                        const std::string& description) {
  return {.name = std::string(q.name),
          .type = ParamType::kNumber,
          .required = required,
          .description = description.empty() ? std::string(q.what) : description,
          .min = q.lo,
          .max = q.hi,
          .min_open = q.lo_open,
          .max_open = q.hi_open};
}

ParamDoc page_limit_param(std::int64_t max_page, std::int64_t default_page) {
  return {.name = "limit",
          .type = ParamType::kInteger,
          .description = "page size",
          .min = 1,
          .max = static_cast<double>(max_page),
          .fallback = default_page};
}

ParamDoc page_offset_param(const std::string& what) {
  return {.name = "offset",
          .type = ParamType::kInteger,
          .description = what,
          .min = 0,
          .max = kMaxParamInteger,
          .fallback = 0};
}

}  // namespace repose::api
