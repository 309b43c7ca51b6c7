// A measured dataset for the closed loop: one Observation per measurement plus the names of its
// covariate columns (every numeric column beyond the model's own, with no list of names built in)
// and its label (non-numeric) columns. Built from already-parsed columns, so CSV files and JSON
// requests go through the same checks. Angles in degrees (as the model's), everything else SI.
// Plain value; safe to share read-only between threads.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/observation.hpp"

namespace repose::model {

// Bad measurement input: the message names the column (and line, when known) and the allowed
// range.
class MeasurementError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Parsed columns of one dataset, column-major. `source_line[i]` is the input line of row i
// (for messages); empty means rows are numbered from line 2 (a CSV after its header).
struct MeasurementColumns {
  std::vector<std::string> numeric_names;
  std::vector<std::vector<double>> numeric;
  std::vector<std::string> label_names;
  std::vector<std::vector<std::string>> labels;
  std::vector<std::size_t> source_line;
};

// Values assumed when a column is absent.
struct MeasurementDefaults {
  std::optional<double> mu_s;  // required unless the data has a mu_s column
  std::optional<double> mu_r;  // required unless the data has a mu_r column
  double drum_diameter_m = kPaperDrumDiameterM;
};

struct MeasurementSet {
  std::string name;
  std::vector<Observation> rows;
  std::vector<std::string> covariates;  // numeric columns beyond the model's own, input order
  std::map<std::string, std::vector<std::string>, std::less<>> labels;
  bool sd_given = false;   // aor_sd_deg was a column (else sd_deg = 1 and unit weights)
  bool rpm_given = false;  // speed came as rpm (else as froude)
  std::vector<std::size_t> source_line;  // input line of each row

  std::size_t size() const { return rows.size(); }
  // The values of a named variable (see variable() in observation.hpp) over all rows.
  std::vector<double> values(const std::string& variable_name) const;
};

// How many distinct values v holds (exact comparison).
std::size_t distinct_count(std::vector<double> v);

// The model's own columns; every other numeric column is a covariate.
bool is_model_column(const std::string& name);

// Checks and converts: `aor_deg` and one of `rpm` / `froude` are required; `mu_s`, `mu_r` unless
// defaulted; optional `aor_sd_deg` (> 0) and `drum_diameter_m` (> 0). Every value must be finite;
// aor_deg in (0, 90), rpm and froude >= 0, mu_s and mu_r >= 0. When both rpm and froude are given
// they must agree. Throws MeasurementError naming the column and line.
MeasurementSet measurements_from_columns(const MeasurementColumns& columns,
                                         const MeasurementDefaults& defaults = {});

// The set without the given rows (1-based, in any order; rows beyond the set are ignored):
// observations, labels and source lines alike.
MeasurementSet without_rows(const MeasurementSet& set, const std::vector<std::size_t>& rows);

// True when every row has the same value of the variable (relative spread below 1e-12).
bool is_constant(const std::vector<double>& values);

}  // namespace repose::model
