// The measurement dataset routes without sockets: replacing a stored dataset with ?replace=true,
// deleting one, both refused while a stored model extension references the dataset, and the
// answer to a body that is neither JSON nor sent as text/csv; a stored rpm reads back as given.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "api/measurement_routes.hpp"
#include "model/observation.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class MeasurementRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_measurement_routes(router_, *context_);
  }
  Response post(const std::string& target, const std::string& body,
                const std::string& content_type) {
    Request r;
    r.method = "POST";
    EXPECT_TRUE(parse_target(target, &r));
    r.content_type = content_type;
    r.body = body;
    return router_.dispatch(r);
  }
  // Records a model extension found on the named dataset, as POST /v1/model/extend does.
  void extend(const std::string& name) {
    const auto d = store_->datasets().get(name);
    ASSERT_TRUE(d);
    storage::ModelVersionRecord v;
    v.preset = "quick";
    v.form = "test";
    storage::ExtensionRecord e;
    e.dataset_id = d->id;
    e.baseline = "current";
    e.term = "humidity_pct";
    store_->datasets().insert_extension(&v, e);
  }
};

const char* kTwoRows = "rpm,mu_s,mu_r,aor_deg\n5,0.8,0.35,37.3\n20,0.8,0.35,40.3\n";
const char* kThreeRows =
    "rpm,mu_s,mu_r,aor_deg\n5,0.8,0.35,37.3\n10,0.8,0.35,38.1\n20,0.8,0.35,40.3\n";

TEST_F(MeasurementRoutes, ReplaceTrueReplacesTheStoredRowsAndKeepsTheId) {
  const Response first = post("/v1/measurements?name=m", kTwoRows, "text/csv");
  ASSERT_EQ(first.status, 201) << first.body;
  const Response again = post("/v1/measurements?name=m", kThreeRows, "text/csv");
  EXPECT_EQ(again.status, 409);
  EXPECT_EQ(error_of(again)["field"], "name");
  EXPECT_EQ(json::parse(call("GET", "/v1/measurements/m").body)["n"], 2);

  const Response replaced = post("/v1/measurements?name=m&replace=true", kThreeRows, "text/csv");
  ASSERT_EQ(replaced.status, 200) << replaced.body;
  EXPECT_EQ(json::parse(replaced.body)["id"], json::parse(first.body)["id"]);
  EXPECT_EQ(json::parse(call("GET", "/v1/measurements/m").body)["n"], 3);
  EXPECT_EQ(json::parse(call("GET", "/v1/measurements").body)["datasets"].size(), 1u);

  // A new name with replace=true is simply created; a JSON body takes ?replace too.
  EXPECT_EQ(post("/v1/measurements?replace=true", kTwoRows, "text/csv").status, 400);
  const std::string js = R"({"name":"j","rows":[{"rpm":5,"mu_s":0.8,"mu_r":0.35,"aor_deg":37.3}]})";
  EXPECT_EQ(post("/v1/measurements?replace=true", js, "application/json").status, 201);
  EXPECT_EQ(post("/v1/measurements?replace=true", js, "application/json").status, 200);
  EXPECT_EQ(post("/v1/measurements", js, "application/json").status, 409);
}

TEST_F(MeasurementRoutes, DeleteRemovesTheDatasetAndAnswers404Once) {
  ASSERT_EQ(post("/v1/measurements?name=m", kTwoRows, "text/csv").status, 201);
  const Response del = call("DELETE", "/v1/measurements/m");
  ASSERT_EQ(del.status, 200) << del.body;
  EXPECT_EQ(json::parse(del.body)["deleted"], true);
  EXPECT_EQ(call("GET", "/v1/measurements/m").status, 404);
  const Response gone = call("DELETE", "/v1/measurements/m");
  EXPECT_EQ(gone.status, 404);
  EXPECT_EQ(error_of(gone)["code"], "not_found");
  EXPECT_EQ(error_of(gone)["field"], "name");
  // The name is free again.
  EXPECT_EQ(post("/v1/measurements?name=m", kThreeRows, "text/csv").status, 201);
}

TEST_F(MeasurementRoutes, AnExtendedDatasetIsNeitherDeletedNorReplaced) {
  ASSERT_EQ(post("/v1/measurements?name=m", kTwoRows, "text/csv").status, 201);
  extend("m");
  const Response del = call("DELETE", "/v1/measurements/m");
  EXPECT_EQ(del.status, 409);
  EXPECT_EQ(error_of(del)["code"], "conflict");
  EXPECT_NE(error_of(del)["message"].get<std::string>().find("extension"), std::string::npos);
  const Response rep = post("/v1/measurements?name=m&replace=true", kThreeRows, "text/csv");
  EXPECT_EQ(rep.status, 409);
  EXPECT_EQ(json::parse(call("GET", "/v1/measurements/m").body)["n"], 2);
}

TEST_F(MeasurementRoutes, ACsvWithoutItsContentTypeIsToldToSendTextCsv) {
  // No Content-Type: read as JSON, the route's first media type.
  const Response r = post("/v1/measurements?name=m", kTwoRows, "");
  EXPECT_EQ(r.status, 400);
  const json e = error_of(r);
  EXPECT_EQ(e["code"], "bad_json");
  EXPECT_EQ(e["field"], "Content-Type");
  const std::string m = e["message"];
  EXPECT_NE(m.find("not valid JSON"), std::string::npos) << m;
  EXPECT_NE(m.find("application/json"), std::string::npos) << m;
  EXPECT_NE(m.find("Content-Type: text/csv"), std::string::npos) << m;
  // A JSON body that is valid JSON but breaks the route's rules keeps its own message.
  const Response bad = post("/v1/measurements", R"({"rows":[]})", "application/json");
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(error_of(bad)["field"], "name");
}

TEST_F(MeasurementRoutes, AStoredRpmReadsBackAsGiven) {
  // 5 rpm in the 0.14 m drum went through froude and came back as 4.999999999999999.
  ASSERT_EQ(post("/v1/measurements?name=m",
                 "rpm,mu_s,mu_r,aor_deg,drum_diameter_m\n5,0.8,0.35,37.3,0.14\n"
                 "7.3,0.8,0.35,38.1,0.3\n20,0.8,0.35,40.3,0.14\n",
                 "text/csv")
                .status,
            201);
  const json cols = json::parse(call("GET", "/v1/measurements/m").body).at("columns");
  EXPECT_EQ(cols["rpm"], json::parse("[5, 7.3, 20]")) << cols["rpm"];
  // A dataset given in froude alone still reads rpm derived from it.
  ASSERT_EQ(
      post("/v1/measurements?name=f", "froude,mu_s,mu_r,aor_deg\n0.1,0.8,0.35,37.3\n", "text/csv")
          .status,
      201);
  const json f = json::parse(call("GET", "/v1/measurements/f").body).at("columns");
  EXPECT_NEAR(f["rpm"][0].get<double>(), model::rpm_from_froude(0.1, 0.14), 1e-12);
}

}  // namespace
}  // namespace repose::api
