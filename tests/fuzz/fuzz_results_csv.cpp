// libFuzzer target: model::parse_results_csv (POST /v1/results/import, `repose fit`, `repose
// calibrate`) on the bytes as text, for both ResultsKind values. CsvError and MeasurementError are
// expected outcomes (their messages must serialise as JSON: they become error bodies); any other
// exception or a sanitizer report is a crash. What it accepts must hold its documented ranges.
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

void check(std::string_view text, model::ResultsKind kind) {
  model::ResultsCsv csv;
  try {
    csv = model::parse_results_csv(text, kind);
  } catch (const text::CsvError& e) {
    (void)nlohmann::json{{"message", e.what()}, {"field", e.column_name()}}.dump();
    return;
  } catch (const model::MeasurementError& e) {
    (void)nlohmann::json{{"message", e.what()}, {"field", e.column()}}.dump();
    return;
  }
  if (csv.observations.empty()) fuzz::fail("accepted without observations");
  if (csv.lines.size() != csv.observations.size()) fuzz::fail("one line per observation");
  for (const auto& o : csv.observations) {
    const bool ok = std::isfinite(o.froude) && o.froude > 0 && o.mu_s >= 0 && o.mu_r >= 0 &&
                    o.aor_deg > 0 && o.aor_deg < 90 && o.sd_deg > 0 && o.drum_diameter_m > 0;
    if (!ok) fuzz::fail("accepted an observation outside the documented ranges");
    for (const auto& [name, value] : o.covariates)
      if (!std::isfinite(value)) fuzz::fail("non-finite covariate " + name);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check(text, model::ResultsKind::kResults);
  check(text, model::ResultsKind::kMeasurements);
  return 0;
}
