#include "model/measurements_csv.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "quantities/input_ranges.hpp"

namespace repose::model {
namespace {

using text::ColumnType;
using text::CsvTable;

// The model's own columns and their ranges (quantities/input_ranges.hpp), as in a job spec, a
// prediction and a calibration.
constexpr const quantities::InputRange* kColumnRanges[] = {
    &quantities::kRpm, &quantities::kFroude,   &quantities::kAorDeg,       &quantities::kMuS,
    &quantities::kMuR, &quantities::kAorSdDeg, &quantities::kDrumDiameterM};

CsvTable read_table(std::string_view text) {
  std::map<std::string, ColumnType, std::less<>> declared;
  for (const quantities::InputRange* r : kColumnRanges)
    declared[std::string(r->name)] = ColumnType::kNumber;
  // A results export read as measurements (repose diagnose on a study's CSV): its identity
  // columns are labels; a fill seed is no covariate, and a spec hash may look like a number.
  for (const char* name : kIdentityColumns) declared[name] = ColumnType::kLabel;
  CsvTable t = CsvTable::parse(text, declared);
  if (t.rows() == 0) throw text::CsvError(1, 0, "", "no data rows after the header");
  return t;
}

MeasurementSet measurements_of(const CsvTable& t, const MeasurementDefaults& defaults) {
  MeasurementColumns c;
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
  return measurements_from_columns(c, defaults);
}

}  // namespace

MeasurementSet parse_measurements_csv(std::string_view text, const MeasurementDefaults& defaults) {
  return measurements_of(read_table(text), defaults);
}

ResultsCsv parse_results_csv(std::string_view text, ResultsKind kind) {
  const CsvTable t = read_table(text);
  MeasurementDefaults defaults;
  if (kind == ResultsKind::kResults) {
    for (const char* name : {"mu_s", "mu_r"}) {
      if (t.index(name) >= 0) continue;
      std::string header;
      for (const auto& n : t.names()) header += (header.empty() ? "" : ",") + n;
      throw MeasurementError(
          "missing column '" + std::string(name) + "'; the header has: " + header, 1, name);
    }
  } else {
    defaults.mu_s = defaults.mu_r = 0.0;  // what a calibration finds, not reads
  }
  MeasurementSet set = measurements_of(t, defaults);
  ResultsCsv out;
  out.has_sd = set.sd_given;
  out.covariates = set.covariates;
  out.lines = set.source_line;
  for (std::size_t i = 0; i < set.size(); ++i) {
    RowIdentity id;
    std::string* cells[] = {&id.seed, &id.warm_start, &id.spec_hash, &id.engine_version};
    for (std::size_t k = 0; k < std::size(kIdentityColumns); ++k)
      if (const auto it = set.labels.find(kIdentityColumns[k]); it != set.labels.end())
        *cells[k] = it->second[i];
    id.rpm = set.rows[i].rpm;
    out.identities.push_back(std::move(id));
  }
  out.observations = std::move(set.rows);
  return out;
}

std::string measurements_csv_format() {
  const auto range = [](const quantities::InputRange& r) {
    return std::string(r.name) + " " + r.text();
  };
  std::ostringstream drum;
  drum << kPaperDrumDiameterM;
  return "A header row, then one row per observation. Columns: " + range(quantities::kAorDeg) +
         " and " + range(quantities::kRpm) + " or " + range(quantities::kFroude) +
         " required (given both, they must agree within 0.1 %), " + range(quantities::kMuS) +
         " and " + range(quantities::kMuR) + " required, " + range(quantities::kAorSdDeg) +
         " and " + range(quantities::kDrumDiameterM) + " (default " + drum.str() +
         ") optional. Every other numeric column is a covariate, every text column a label (a "
         "results export's seed, warm_start, spec_hash and engine_version are always text).";
}

}  // namespace repose::model
