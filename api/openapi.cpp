#include "api/openapi.hpp"

#include <map>

namespace repose::api {
namespace {

const std::map<int, std::string>& status_texts() {
  static const std::map<int, std::string> kTexts = {{200, "OK"},
                                                    {202, "Accepted"},
                                                    {400, "Malformed request"},
                                                    {401, "Unauthorized"},
                                                    {404, "Not found"},
                                                    {405, "Method not allowed"},
                                                    {409, "Conflict"},
                                                    {413, "Body too large"},
                                                    {422, "Value out of range"},
                                                    {500, "Internal error"}};
  return kTexts;
}

nlohmann::json error_schema_ref() {
  return {{"application/json", {{"schema", {{"$ref", "#/components/schemas/Error"}}}}}};
}

}  // namespace

nlohmann::json openapi_document(const Router& router, const std::string& version) {
  nlohmann::json paths = nlohmann::json::object();
  for (const Route& route : router.routes()) {
    nlohmann::json op = {{"summary", route.doc.summary},
                         {"operationId", route.method + " " + route.pattern}};
    nlohmann::json params = nlohmann::json::array();
    for (std::size_t at = route.pattern.find('{'); at != std::string::npos;
         at = route.pattern.find('{', at + 1)) {
      const std::size_t end = route.pattern.find('}', at);
      params.push_back({{"name", route.pattern.substr(at + 1, end - at - 1)},
                        {"in", "path"},
                        {"required", true},
                        {"schema", {{"type", "integer"}, {"minimum", 1}}}});
    }
    for (const ParamDoc& p : route.doc.query) {
      params.push_back({{"name", p.name},
                        {"in", "query"},
                        {"required", p.required},
                        {"description", p.description},
                        {"schema", {{"type", p.type}}}});
    }
    if (!params.empty()) op["parameters"] = params;
    if (!route.doc.request_body.empty()) {
      const bool json_body = route.doc.request_body == "application/json";
      nlohmann::json schema = {{"type", json_body ? "object" : "string"}};
      nlohmann::json content = nlohmann::json::object();
      content[route.doc.request_body] = {{"schema", schema}};
      op["requestBody"] = {{"required", true}, {"content", content}};
    }
    nlohmann::json responses = nlohmann::json::object();
    for (int status : route.doc.responses) {
      const std::string text = status_texts().count(status) ? status_texts().at(status) : "";
      if (status >= 400) {
        responses[std::to_string(status)] = {{"description", text},
                                             {"content", error_schema_ref()}};
      } else {
        nlohmann::json content = nlohmann::json::object();
        for (const auto& media : route.doc.produces) content[media] = nlohmann::json::object();
        responses[std::to_string(status)] = {{"description", text}, {"content", content}};
      }
    }
    if (route.mutating) {
      responses["401"] = {{"description", status_texts().at(401)}, {"content", error_schema_ref()}};
      nlohmann::json requirement = nlohmann::json::object();
      requirement["bearer"] = nlohmann::json::array();
      op["security"] = nlohmann::json::array({requirement});
    }
    if (!route.doc.request_body.empty()) {
      responses["413"] = {{"description", status_texts().at(413)}, {"content", error_schema_ref()}};
    }
    op["responses"] = responses;
    std::string method = route.method;
    for (char& ch : method) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    paths[route.pattern][method] = op;
  }
  return {
      {"openapi", "3.1.0"},
      {"info",
       {{"title", "Repose"},
        {"version", version},
        {"description",
         "Rotating-drum DEM jobs, a fitted dynamic angle-of-repose model and its predictions."}}},
      {"paths", paths},
      {"components",
       {{"securitySchemes", {{"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}},
        {"schemas",
         {{"Error",
           {{"type", "object"},
            {"required", {"error"}},
            {"properties",
             {{"error",
               {{"type", "object"},
                {"required", {"code", "message"}},
                {"properties",
                 {{"code", {{"type", "string"}}},
                  {"message", {{"type", "string"}}},
                  {"field", {{"type", {"string", "null"}}}}}}}}}}}}}}}}};
}

}  // namespace repose::api
