// The error a result's mean carries (aor_sd_deg) is stored and read back, and it is what a fit
// weights by: a row stored before the column existed falls back to its series std, and no row
// gets more weight than the floor allows.
#include <gtest/gtest.h>

#include <filesystem>

#include "model/observation.hpp"
#include "storage/store.hpp"

namespace repose::storage {
namespace {

TEST(ResultError, StoredReadBackAndUsedByTheFit) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("repose_result_error_" +
                    std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    Store store((dir / "test.db").string());
    ResultRecord r;
    r.preset = "quick";
    r.aor_mean_deg = 39.8;
    r.aor_std_deg = 0.65;  // the series' scatter
    r.aor_sd_deg = 0.18;   // the error of its mean
    store.results().insert(r);
    r.aor_sd_deg.reset();
    store.results().insert(r);
    r.aor_std_deg = 0.0;
    store.results().insert(r);
    const auto rows = store.results().list("quick", 10, 0);  // oldest first
    ASSERT_EQ(rows.size(), 3u);
    const ResultRecord *a = &rows[0], *b = &rows[1];
    ASSERT_TRUE(a->aor_sd_deg);
    EXPECT_EQ(*a->aor_sd_deg, 0.18);
    EXPECT_FALSE(b->aor_sd_deg);
    // The fit reads the stored numbers (fit_rows) and model::fit_sd_deg decides the weight.
    const auto fit = store.results().fit_rows("quick");
    ASSERT_EQ(fit.size(), 3u);
    EXPECT_EQ(fit[0].aor_sd_deg, 0.18);
    EXPECT_FALSE(fit[1].aor_sd_deg);
    EXPECT_EQ(fit[1].aor_std_deg, 0.65);
    EXPECT_EQ(model::fit_sd_deg(fit[0].aor_sd_deg, fit[0].aor_std_deg), 0.18);
    EXPECT_EQ(model::fit_sd_deg(fit[1].aor_sd_deg, fit[1].aor_std_deg), 0.65);
    EXPECT_EQ(fit[2].aor_std_deg, 0.0);
    EXPECT_EQ(model::fit_sd_deg(fit[2].aor_sd_deg, fit[2].aor_std_deg), 0.1);  // the floor
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace repose::storage
