// The OpenAPI document of the whole service router, and its agreement with what the handlers
// check: every documented bound, allowed value and type is probed just outside (refused, naming
// the parameter or field) and at the bound (not refused as out of range), for query parameters
// and for the job spec, batch-prediction and calibration bodies.
#include "api/openapi.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>
#include <set>

#include "api/diagnosis_routes.hpp"
#include "api/job_routes.hpp"
#include "api/model_routes.hpp"
#include "api/preset_routes.hpp"
#include "api/query.hpp"
#include "api/result_routes.hpp"
#include "spec/spec_json.hpp"
#include "api/sweep_routes.hpp"
#include "api/system_routes.hpp"
#include "engine/drum/spec.hpp"
#include "quantities/input_ranges.hpp"
#include "service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class OpenApiDocument : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
    add_result_routes(router_, *context_);
    add_model_routes(router_, *context_);
    add_diagnosis_routes(router_, *context_);
    add_preset_routes(router_, *context_);
    add_system_routes(router_, *context_, metrics_);
    doc_ = openapi_document(router_, "test-version");
  }
  json error_of(const Response& r) {
    const json body = json::parse(r.body, nullptr, false);  // CSV and HTML answers are no errors
    return body.is_object() ? body.value("error", json()) : json();
  }
  // Posts `base` with one field of `schema` set just outside its documented schema (in the first
  // element of base[array_key] when that is given): each must be refused naming that field.
  void probe_fields(const std::string& path, const json& schema, const json& base,
                    const std::string& array_key, int* probes);
  json doc_;
};

std::string text_of(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.dump();
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v.get<double>());
  return buffer;
}

json bound(const json& s, const char* key) {
  return s["type"] == "integer" ? json(s[key].get<std::int64_t>()) : json(s[key].get<double>());
}

// Values just outside a documented scalar schema (each must be refused), and at its bounds.
std::vector<json> outside(const json& s) {
  std::vector<json> out;
  const bool integer = s.value("type", "") == "integer";
  auto beyond = [&](const char* key, double sign) {
    if (integer) return json(s[key].get<std::int64_t>() + static_cast<std::int64_t>(sign));
    const double v = s[key].get<double>();
    return json(v + sign * std::max(1e-6, std::abs(v) * 1e-6));
  };
  if (s.contains("maximum")) out.push_back(beyond("maximum", 1));
  if (s.contains("minimum")) out.push_back(beyond("minimum", -1));
  if (s.contains("exclusiveMinimum")) out.push_back(bound(s, "exclusiveMinimum"));
  if (s.contains("exclusiveMaximum")) out.push_back(bound(s, "exclusiveMaximum"));
  if (s.contains("enum")) out.push_back("no-such-value");
  if (s.value("type", "") == "boolean") out.push_back("maybe");
  if (integer) out.push_back(1.5);
  return out;
}

std::vector<json> at_bounds(const json& s) {
  std::vector<json> out;
  for (const char* k : {"minimum", "maximum"})
    if (s.contains(k)) out.push_back(bound(s, k));
  for (const auto& v : s.value("enum", json::array())) out.push_back(v);
  return out;
}

// An error about `field` for its value (a spec's type errors are invalid_spec).
bool refuses(const json& error, const std::string& field) {
  static const std::set<std::string> codes = {"out_of_range", "bad_request", "invalid_spec"};
  return !error.is_null() && error.value("field", json()) == field &&
         codes.count(error["code"].get<std::string>());
}

void OpenApiDocument::probe_fields(const std::string& path, const json& schema, const json& base,
                                   const std::string& array_key, int* probes) {
  for (const auto& [key, field] : schema["properties"].items()) {
    const json s = field.contains("anyOf") ? field["anyOf"][0] : field;
    for (const auto& value : outside(s)) {
      json body = base;
      std::string name = key;
      if (array_key.empty()) {
        body[key] = value;
      } else {
        body[array_key][0][key] = value;
        name = array_key + "[0]." + key;
      }
      const Response r = call("POST", path, body.dump());
      // A batch prediction refuses a bad point in that point's place (a 200 for the others).
      const json answer = json::parse(r.body);
      const json error = answer.contains("predictions")
                             ? answer["predictions"][0].value("error", json())
                             : answer.value("error", json());
      EXPECT_TRUE(refuses(error, name)) << path << " " << body.dump() << " -> " << r.body;
      ++*probes;
    }
  }
}

TEST(OperationId, IsTheMethodAndPathInCamelCase) {
  EXPECT_EQ(operation_id("GET", "/v1/jobs/{id}"), "getJob");
  EXPECT_EQ(operation_id("GET", "/v1/jobs/{id}/series"), "getJobSeries");
  EXPECT_EQ(operation_id("DELETE", "/v1/jobs/{id}"), "deleteJob");
  EXPECT_EQ(operation_id("GET", "/v1/jobs"), "getJobs");
  EXPECT_EQ(operation_id("GET", "/v1/predict/rpm"), "getPredictRpm");
  EXPECT_EQ(operation_id("POST", "/v1/results/import"), "postResultsImport");
  EXPECT_EQ(operation_id("GET", "/openapi.json"), "getOpenapiJson");
  EXPECT_EQ(operation_id("GET", "/"), "getRoot");
}

TEST_F(OpenApiDocument, EveryOperationHasAnIdentifierIdAndSchemas) {
  const std::regex identifier("[a-z][A-Za-z0-9]*");
  std::set<std::string> ids;
  for (const auto& [path, ops] : doc_.at("paths").items()) {
    for (const auto& [method, op] : ops.items()) {
      const std::string id = op.at("operationId");
      EXPECT_TRUE(std::regex_match(id, identifier)) << id;
      EXPECT_TRUE(ids.insert(id).second) << id;
      bool success = false;
      for (const auto& [status, response] : op.at("responses").items()) {
        if (status[0] != '2') continue;
        success = true;
        ASSERT_FALSE(response.at("content").empty()) << method << " " << path;
        for (const auto& [media, content] : response["content"].items())
          EXPECT_FALSE(content.at("schema").empty()) << method << " " << path << " " << media;
      }
      EXPECT_TRUE(success) << method << " " << path;
      if (op.contains("requestBody")) {
        for (const auto& [media, content] : op["requestBody"]["content"].items())
          EXPECT_FALSE(content.at("schema").empty()) << method << " " << path << " " << media;
      }
    }
  }
  // Every $ref names a component.
  const std::string text = doc_.dump();
  const std::regex ref("\"#/components/schemas/([A-Za-z]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ref); it != std::sregex_iterator();
       ++it) {
    EXPECT_TRUE(doc_["components"]["schemas"].contains((*it)[1].str())) << (*it)[1].str();
  }
}

TEST_F(OpenApiDocument, StatesServersLimitsTypesAndEnums) {
  EXPECT_EQ(doc_["servers"][0]["url"], "http://127.0.0.1:8080");
  EXPECT_EQ(doc_["info"]["version"], "test-version");
  EXPECT_EQ(doc_["info"]["x-limits"]["max_json_depth"], kMaxJsonDepth);
  const json& predict = doc_["paths"]["/v1/predict"];
  EXPECT_EQ(predict["post"]["requestBody"]["content"]["application/json"]["schema"]["properties"]
                   ["points"]["maxItems"],
            kMaxBatchPoints);
  for (const auto& p : doc_["paths"]["/v1/predict/rpm"]["get"]["parameters"]) {
    if (p["name"] == "extrapolate") {
      EXPECT_EQ(p["schema"]["type"], "boolean");
    } else if (p["name"] == "preset") {
      EXPECT_EQ(p["schema"]["enum"], json(engine::preset_names()));
    } else if (p["name"] == "mu_s") {
      EXPECT_EQ(p["schema"]["maximum"], quantities::kMuS.hi);
    } else if (p["name"] == "aor_deg") {
      EXPECT_EQ(p["schema"]["exclusiveMinimum"], 0.0);
      EXPECT_EQ(p["schema"]["exclusiveMaximum"], 90.0);
    }
  }
  const json& spec = doc_["components"]["schemas"]["Spec"]["properties"];
  EXPECT_EQ(spec["drum_diameter_m"]["minimum"], quantities::kDrumDiameterM.lo);
  EXPECT_EQ(spec["cylinder_mu_s"]["anyOf"][1]["const"], "inf");
  EXPECT_EQ(spec["mode"]["enum"], json::array({"fixed", "auto"}));
  EXPECT_EQ(spec["rpm"]["minimum"], 0.1);
  EXPECT_EQ(doc_["paths"]["/v1/results/import"]["post"]["requestBody"]["content"].begin().key(),
            "text/csv");
  EXPECT_EQ(doc_["paths"]["/v1/jobs/{id}/series"]["get"]["responses"]["200"]["content"].size(), 2u);
  EXPECT_EQ(doc_["paths"]["/v1/presets"]["get"]["operationId"], "getPresets");
  const json& presets = doc_["components"]["schemas"]["PresetList"]["properties"]["presets"];
  EXPECT_EQ(presets["items"]["properties"]["name"]["enum"], json(engine::preset_names()));
  const json& sweeps = doc_["paths"]["/v1/sweeps"]["get"];
  EXPECT_EQ(sweeps["operationId"], "getSweeps");
  EXPECT_EQ(sweeps["parameters"][0]["schema"]["maximum"], kMaxSweepListSize);
}

TEST_F(OpenApiDocument, TheCovariateMapIsNoParameterOfItsOwn) {
  const Response r = call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&covariates=1");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(error_of(r)["code"], "unknown_field");
  EXPECT_EQ(error_of(r)["field"], "covariates");
}

TEST_F(OpenApiDocument, TheResolvedSpecSchemaListsWhatSpecToJsonWrites) {
  const json& schema = doc_["components"]["schemas"]["ResolvedSpec"];
  for (const auto& preset : engine::preset_names()) {
    engine::DrumSpec spec;
    ASSERT_TRUE(engine::preset_spec(preset, &spec));
    const json written = spec::spec_to_json(spec);
    for (const auto& [key, value] : written.items())
      EXPECT_TRUE(schema["properties"].contains(key)) << preset << " " << key;
    for (const auto& key : schema["required"]) EXPECT_TRUE(written.contains(key)) << key;
  }
  // The posted spec takes every field the resolved one has.
  for (const auto& [key, value] : schema["properties"].items())
    EXPECT_TRUE(doc_["components"]["schemas"]["Spec"]["properties"].contains(key)) << key;
}

TEST_F(OpenApiDocument, QueryParametersAreRefusedJustOutsideTheirDocumentedSchemas) {
  ASSERT_EQ(
      call("POST", "/v1/results/import?preset=quick", "rpm,mu_s,mu_r,aor_deg\n10,0.5,0.2,35\n")
          .status,
      200);
  Request csv;
  csv.method = "POST";
  ASSERT_TRUE(parse_target("/v1/measurements?name=plant", &csv));
  csv.content_type = "text/csv";
  csv.body =
      "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.8,0.35,37.25,0.33\n10,0.8,0.35,37.94,1.4\n"
      "20,0.8,0.35,40.28,0.67\n30,0.8,0.35,42.71,0.91\n";
  ASSERT_EQ(router_.dispatch(csv).status, 201);
  int probes = 0;
  for (const auto& [path, ops] : doc_.at("paths").items()) {
    for (const auto& [method, op] : ops.items()) {
      if (!op.contains("parameters") || path.find('{') != std::string::npos) continue;
      // A valid query: every required parameter at a valid value.
      std::map<std::string, std::string> base;
      for (const auto& p : op["parameters"]) {
        if (!p["required"].get<bool>()) continue;
        const json& s = p["schema"];
        base[p["name"]] = s.contains("enum")      ? s["enum"][0].get<std::string>()
                          : s.contains("minimum") ? text_of(bound(s, "minimum"))
                          : s.contains("exclusiveMinimum")
                              ? text_of(s["exclusiveMinimum"].get<double>() + 1.0)
                              : std::string("plant");
      }
      // A structured binding cannot be captured before C++20's P1091 (clang 16).
      auto target = [&, &path = path](const std::string& name, const json& value) {
        std::string t = path + "?";
        auto q = base;
        q[name] = text_of(value);
        for (const auto& [k, v] : q) t += k + "=" + v + "&";
        return t;
      };
      std::string upper = method;
      for (char& c : upper) c = static_cast<char>(std::toupper(c));
      for (const auto& p : op["parameters"]) {
        const std::string name = p["name"];
        if (p.value("explode", false)) continue;  // covariates: names known only at run time
        for (const auto& v : outside(p["schema"])) {
          const Response r = call(upper, target(name, v), upper == "POST" ? "x" : "");
          EXPECT_TRUE(refuses(error_of(r), name))
              << upper << " " << target(name, v) << " -> " << r.status << " " << r.body;
          ++probes;
        }
        for (const auto& v : at_bounds(p["schema"])) {
          const Response r = call(upper, target(name, v), "");
          EXPECT_FALSE(refuses(error_of(r), name))
              << upper << " " << target(name, v) << " -> " << r.body;
          ++probes;
        }
      }
    }
  }
  EXPECT_GT(probes, 60);
}

TEST_F(OpenApiDocument, BodyFieldsAreRefusedJustOutsideTheirDocumentedSchemas) {
  int probes = 0;
  auto body_schema = [&](const char* path) {
    return doc_["paths"][path]["post"]["requestBody"]["content"]["application/json"]["schema"];
  };
  const json job = {{"preset", "tiny"}, {"mu_s", 0.5}, {"mu_r", 0.1}, {"rpm", 20}};
  json spec = body_schema("/v1/jobs");
  spec["properties"].erase("contact_law");     // ignored, any value
  spec["properties"].erase("engine_version");  // ignored
  probe_fields("/v1/jobs", spec, job, "", &probes);

  const json predict = {{"points", {{{"mu_s", 0.5}, {"mu_r", 0.1}, {"rpm", 20}}}}};
  const json points = body_schema("/v1/predict")["properties"]["points"]["items"];
  probe_fields("/v1/predict", points, predict, "points", &probes);
  json top = body_schema("/v1/predict");
  top["properties"].erase("points");
  probe_fields("/v1/predict", top, predict, "", &probes);

  const json calibrate = {{"measurements", {{{"rpm", 10}, {"aor_deg", 38}}}}};
  const json schema = body_schema("/v1/calibrate");
  probe_fields("/v1/calibrate", schema["properties"]["measurements"]["items"], calibrate,
               "measurements", &probes);
  top = schema;
  top["properties"].erase("measurements");
  probe_fields("/v1/calibrate", top, calibrate, "", &probes);
  EXPECT_GT(probes, 80);
}

}  // namespace
}  // namespace repose::api
