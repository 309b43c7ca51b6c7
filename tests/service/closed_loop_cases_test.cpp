// The use cases of the measured data (service/datasets.hpp, results.hpp, diagnose.hpp) without
// HTTP: what each refuses, in which order, and what an import stores.
#include <gtest/gtest.h>

#include "service/datasets.hpp"
#include "service/diagnose.hpp"
#include "service/error.hpp"
#include "service/results.hpp"
#include "tests/api/service_fixture.hpp"
#include "tests/service/refusal.hpp"

namespace repose::service {
namespace {

class DataCases : public api::ServiceFixture {
 protected:
  static DatasetRecord record(const std::string& name) {
    return {0, name, "csv", "rpm,aor_deg\n10,30\n", 1, "{}", ""};
  }
  static ResultRecord result(double aor_deg) {
    ResultRecord r;
    r.preset = "tiny";
    r.aor_mean_deg = aor_deg;
    r.engine_version = "import:test";
    r.contact_law = "external";
    return r;
  }
};

TEST_F(DataCases, ANameIsStoredOnceUnlessReplacedAndOnlyAStoredOneIsDeleted) {
  const StoredRecord first = store_dataset(*context_, record("lab"), false);
  EXPECT_FALSE(first.replaced);
  EXPECT_GT(first.record.id, 0);
  EXPECT_EQ(kind_of([&] { store_dataset(*context_, record("lab"), false); }), ErrorKind::kConflict);
  const StoredRecord again = store_dataset(*context_, record("lab"), true);
  EXPECT_TRUE(again.replaced);
  EXPECT_EQ(again.record.id, first.record.id);
  EXPECT_EQ(list_datasets(*context_).size(), 1u);
  EXPECT_TRUE(find_dataset(*context_, "lab"));
  delete_dataset(*context_, "lab");
  EXPECT_FALSE(find_dataset(*context_, "lab"));
  EXPECT_EQ(kind_of([&] { delete_dataset(*context_, "lab"); }), ErrorKind::kNotFound);
}

TEST_F(DataCases, AnImportStoresEveryResultAtOnceAndSchedulesARefitOfItsPreset) {
  std::vector<std::string> landed;
  context_->hooks.results_landed = [&](const std::string& p) { landed.push_back(p); };
  const Imported none = import_results(*context_, "tiny", {}, {});
  EXPECT_TRUE(none.ids.empty());
  EXPECT_TRUE(landed.empty());  // nothing landed: no refit
  const Imported two = import_results(*context_, "tiny", {}, {result(30), result(31)});
  EXPECT_EQ(two.ids.size(), 2u);
  EXPECT_EQ(two.restored_jobs, 0u);
  EXPECT_EQ(landed, (std::vector<std::string>{"tiny"}));
  const ResultPage page = list_results(*context_, "tiny", 1, 0);
  EXPECT_EQ(page.results.size(), 1u);
  EXPECT_EQ(page.total, 2);
}

TEST_F(DataCases, ADiagnosisRefusesAnUnknownBaselineBeforeReadingAndNeedsStoredResults) {
  bool read = false;
  const auto reading = [&] {
    read = true;
    return DiagnosisData{};
  };
  EXPECT_EQ(kind_of([&] { diagnose(*context_, "tiny", "median", {}, reading); }),
            ErrorKind::kOutOfRange);
  EXPECT_FALSE(read);
  EXPECT_EQ(kind_of([&] { results_data(*context_, "tiny"); }), ErrorKind::kOutOfRange);
  EXPECT_EQ(baseline_names().front(), "current");
}

}  // namespace
}  // namespace repose::service
