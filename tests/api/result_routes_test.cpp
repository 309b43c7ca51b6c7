#include "api/result_routes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "service/job_intake.hpp"
#include "engine/contact/model.hpp"
#include "repose/version.hpp"
#include "service_fixture.hpp"

namespace repose::api {
namespace {

class ResultRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    context_->hooks.results_landed = [this](const std::string& p) { landed_.push_back(p); };
    add_result_routes(router_, *context_);
  }
  std::vector<std::string> landed_;
};

TEST_F(ResultRoutes, ImportStoresTaggedResultsAndTriggersARefit) {
  const std::string csv =
      "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n"
      "10,0.5,0.2,30.5,0.4\n"
      "20,0.8,0.35,36.0,0.3\n";
  Response r = call("POST", "/v1/results/import?preset=quick&source=mercurydpm", csv);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(nlohmann::json::parse(r.body).at("imported"), 2);
  EXPECT_EQ(landed_, std::vector<std::string>{"quick"});
  const auto list = nlohmann::json::parse(call("GET", "/v1/results?preset=quick").body);
  ASSERT_EQ(list.at("results").size(), 2u);
  EXPECT_EQ(list["results"][0]["source"], "import:mercurydpm");
  EXPECT_DOUBLE_EQ(list["results"][1]["aor_mean_deg"].get<double>(), 36.0);
  EXPECT_NEAR(list["results"][1]["rpm"].get<double>(), 20.0, 1e-9);
  EXPECT_EQ(nlohmann::json::parse(call("GET", "/v1/results?preset=paper").body)["total"], 0);
}

TEST_F(ResultRoutes, CsvOutputRoundTripsThroughImport) {
  call("POST", "/v1/results/import?preset=tiny",
       "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n15,0.4,0.1,28,0.5\n");
  Response csv = call("GET", "/v1/results", "", "text/csv");
  EXPECT_EQ(csv.content_type, "text/csv");
  EXPECT_EQ(csv.body.substr(0, csv.body.find('\n')),
            "source,preset,rpm,mu_s,mu_r,aor_deg,aor_sd_deg,drum_diameter_m,seed,warm_start,"
            "spec_hash,engine_version");
  Response again = call("POST", "/v1/results/import?preset=tiny&source=copy", csv.body);
  ASSERT_EQ(again.status, 200) << again.body;
  const auto list = nlohmann::json::parse(call("GET", "/v1/results?preset=tiny").body);
  ASSERT_EQ(list["results"].size(), 2u);
  EXPECT_DOUBLE_EQ(list["results"][1]["aor_mean_deg"].get<double>(), 28.0);
  EXPECT_DOUBLE_EQ(list["results"][1]["mu_s"].get<double>(), 0.4);
}

// Issue 31 item 1: an export carries each run's identity, so that importing it into another
// database restores the run as a done job, which a study posted again there does not run again.
TEST_F(ResultRoutes, AnExportWithItsIdentityRestoresItsRunsAsDoneJobsElsewhere) {
  const nlohmann::json doc = {{"preset", "tiny"},
                              {"mu_s", 0.4123456789012345},
                              {"mu_r", 0.1},
                              {"rpm", 15.123456789012345},
                              {"seed", 3}};
  const storage::NewJob job = service::new_job(doc, 1e30);
  const auto id = store_->jobs().insert(job, false).job.id;
  ASSERT_TRUE(store_->jobs().claim_next());
  storage::ResultRecord run;
  run.preset = "tiny";
  run.mu_s = doc["mu_s"];
  run.mu_r = doc["mu_r"];
  run.rpm = doc["rpm"];
  run.drum_diameter_m = 0.08;
  run.aor_mean_deg = 28.123456789012345;
  run.aor_std_deg = 1.1;
  run.aor_sd_deg = 0.2;
  run.steady = true;
  run.engine_version = kVersion;
  run.contact_law = engine::contact_law_label();
  run.spec_json = job.spec_json;
  store_->jobs().complete(id, run, {});
  const std::string csv = call("GET", "/v1/results?preset=tiny", "", "text/csv").body;
  EXPECT_NE(csv.find(",3,false," + job.spec_hash + "," + kVersion + "\n"), std::string::npos)
      << csv;

  // Imported where the run is, nothing is stored twice.
  const auto same =
      nlohmann::json::parse(call("POST", "/v1/results/import?preset=tiny&source=again", csv).body);
  EXPECT_EQ(same["imported"], 0);
  EXPECT_EQ(same["already_present"], 1);

  // Into a fresh database: a done job with the run's figures, bit for bit.
  storage::Store other((dir_ / "other.db").string());
  service::App app{other, models_, {}, "test-version"};
  Router router;
  add_result_routes(router, app);
  auto import_into_other = [&](const std::string& body) {
    Request r;
    r.method = "POST";
    EXPECT_TRUE(parse_target("/v1/results/import?preset=tiny&source=study", &r));
    r.body = body;
    return nlohmann::json::parse(router.dispatch(r).body);
  };
  const auto restored = import_into_other(csv);
  EXPECT_EQ(restored["restored_jobs"], 1) << restored;
  EXPECT_EQ(restored["imported"], 1);
  const auto posted_again = other.jobs().insert(service::new_job(doc, 1e30), false);
  EXPECT_FALSE(posted_again.created);
  EXPECT_EQ(posted_again.job.status, storage::JobStatus::kDone);
  const auto result = other.results().for_job(posted_again.job.id);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->aor_mean_deg, run.aor_mean_deg);
  EXPECT_EQ(result->rpm, run.rpm);
  EXPECT_EQ(result->mu_s, run.mu_s);
  EXPECT_EQ(result->aor_sd_deg, run.aor_sd_deg);
  EXPECT_EQ(result->engine_version, kVersion);
  storage::NewJob warm = service::new_job(doc, 1e30);
  warm.warm_start = true;
  EXPECT_TRUE(other.jobs().insert(warm, false).created);

  // A row computed by another engine version is a plain result, and the answer says why.
  std::string old = csv;
  old.replace(old.rfind(kVersion), std::string(kVersion).size(), "0.0.1");
  old.replace(old.find(job.spec_hash), job.spec_hash.size(), "0123456789abcdef");
  const auto plain = import_into_other(old);
  EXPECT_EQ(plain["restored_jobs"], 0);
  EXPECT_EQ(plain["imported"], 1);
  ASSERT_EQ(plain["not_restored"].size(), 1u);
  EXPECT_NE(plain["not_restored"][0]["why"].get<std::string>().find("engine 0.0.1"),
            std::string::npos);
}

TEST_F(ResultRoutes, BadCsvAndBadPresetAreRejected) {
  Response bad =
      call("POST", "/v1/results/import?preset=tiny", "rpm,mu_s,mu_r,aor_deg\n10,abc,0.1,30\n");
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(nlohmann::json::parse(bad.body)["error"]["code"], "bad_csv");
  EXPECT_EQ(call("POST", "/v1/results/import", "rpm,mu_s,mu_r,aor_deg\n10,0.5,0.1,30\n").status,
            400);
  EXPECT_EQ(call("POST", "/v1/results/import?preset=big", "x").status, 422);
  EXPECT_EQ(call("GET", "/v1/results?limit=0").status, 422);
  EXPECT_TRUE(landed_.empty());
}

// n rows of 9 bytes each ("5,3,1,35\n"): 100 000 of them are 900 KB, the import of issue 30.
std::string short_rows(std::int64_t n) {
  std::string csv = "rpm,mu_s,mu_r,aor_deg\n";
  for (std::int64_t i = 0; i < n; ++i) csv += std::to_string(1 + i % 9) + ",3,1,35\n";
  return csv;
}

TEST_F(ResultRoutes, TheLargestImportIsStoredWhole) {
  Response r = call("POST", "/v1/results/import?preset=quick", short_rows(kMaxImportRows));
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  EXPECT_EQ(nlohmann::json::parse(r.body).at("imported"), kMaxImportRows);
  EXPECT_EQ(store_->results().count("quick"), kMaxImportRows);
  EXPECT_EQ(landed_, std::vector<std::string>{"quick"});
}

TEST_F(ResultRoutes, AnImportOverTheRowLimitIsRefusedNamingItAndStoresNothing) {
  Response r = call("POST", "/v1/results/import?preset=quick", short_rows(kMaxImportRows + 1));
  ASSERT_EQ(r.status, 422) << r.body;
  const auto error = nlohmann::json::parse(r.body).at("error");
  EXPECT_EQ(error.at("code"), "too_many_rows");
  EXPECT_NE(error.at("message").get<std::string>().find("at most 100000"), std::string::npos)
      << error;
  EXPECT_EQ(store_->results().count(""), 0);
  EXPECT_TRUE(landed_.empty());
}

TEST_F(ResultRoutes, ABigImportWithOneBadRowAtTheEndStoresNothing) {
  call("POST", "/v1/results/import?preset=quick", short_rows(3));
  Response r = call("POST", "/v1/results/import?preset=quick",
                    short_rows(kMaxImportRows - 1) + "5,3,1,95\n");  // aor_deg out of range
  ASSERT_EQ(r.status, 400) << r.body;
  EXPECT_EQ(nlohmann::json::parse(r.body)["error"]["field"], "aor_deg");
  EXPECT_EQ(store_->results().count("quick"), 3);  // the earlier rows, untouched
}

}  // namespace
}  // namespace repose::api
