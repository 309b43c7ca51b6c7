#include "api/measurements_csv.hpp"

#include "api/results_csv.hpp"

namespace repose::api {

model::MeasurementSet parse_measurements_csv(std::string_view text,
                                             const model::MeasurementDefaults& defaults) {
  std::map<std::string, ColumnType, std::less<>> declared;
  for (const char* name :
       {"rpm", "froude", "aor_deg", "aor_sd_deg", "mu_s", "mu_r", "drum_diameter_m"})
    declared[name] = ColumnType::kNumber;
  // A results export read as measurements (repose diagnose on a study's CSV): its identity
  // columns are labels; a fill seed is no covariate, and a spec hash may look like a number.
  for (const char* name : kIdentityColumns) declared[name] = ColumnType::kLabel;
  const CsvTable t = CsvTable::parse(text, declared);
  if (t.rows() == 0) throw CsvError(1, 0, "", "no data rows after the header");
  model::MeasurementColumns c;
  for (std::size_t row = 0; row < t.rows(); ++row) c.source_line.push_back(t.line(row));
  for (std::size_t col = 0; col < t.columns(); ++col) {
    if (t.type(col) == ColumnType::kNumber) {
      c.numeric_names.push_back(t.names()[col]);
      auto& v = c.numeric.emplace_back();
      for (std::size_t row = 0; row < t.rows(); ++row) v.push_back(t.number(row, col));
    } else {
      c.label_names.push_back(t.names()[col]);
      auto& v = c.labels.emplace_back();
      for (std::size_t row = 0; row < t.rows(); ++row) v.push_back(t.label(row, col));
    }
  }
  return model::measurements_from_columns(c, defaults);
}

}  // namespace repose::api
