// libFuzzer target: model::parse_measurements_csv (POST /v1/measurements with text/csv, `repose
// diagnose`) on the bytes as text, with the route's defaults (mu_s and mu_r must be columns) and
// with both frictions defaulted. CsvError and model::MeasurementError are expected outcomes (their
// messages must serialise as JSON: they become error bodies); any other exception or a sanitizer
// report is a crash. What it accepts must hold its documented ranges.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "model/measurements_csv.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "text/csv_table.hpp"

using namespace repose;

namespace {

void check(std::string_view text, const model::MeasurementDefaults& defaults) {
  model::MeasurementSet set;
  try {
    set = model::parse_measurements_csv(text, defaults);
  } catch (const text::CsvError& e) {
    (void)nlohmann::json{{"message", e.what()}, {"field", e.column_name()}}.dump();
    return;
  } catch (const model::MeasurementError& e) {
    (void)nlohmann::json{{"message", e.what()}}.dump();
    return;
  }
  if (set.rows.empty()) fuzz::fail("accepted without rows");
  if (set.source_line.size() != set.rows.size()) fuzz::fail("one source line per row");
  for (const auto& o : set.rows) {
    const bool ok = std::isfinite(o.froude) && o.froude >= 0 && std::isfinite(o.mu_s) &&
                    o.mu_s >= 0 && std::isfinite(o.mu_r) && o.mu_r >= 0 && o.aor_deg > 0 &&
                    o.aor_deg < 90 && o.sd_deg > 0 && std::isfinite(o.sd_deg) &&
                    o.drum_diameter_m > 0 && std::isfinite(o.drum_diameter_m);
    if (!ok) fuzz::fail("accepted a row outside the documented ranges");
    for (const auto& [name, value] : o.covariates)
      if (!std::isfinite(value)) fuzz::fail("non-finite covariate " + name);
  }
  for (const auto& name : set.covariates) (void)set.values(name);
  (void)nlohmann::json{{"covariates", set.covariates}}.dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check(text, {});
  model::MeasurementDefaults frictions;
  frictions.mu_s = 0.8;
  frictions.mu_r = 0.35;
  check(text, frictions);
  return 0;
}
