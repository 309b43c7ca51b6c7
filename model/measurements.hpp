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
// range; line() and column() say the same (0 and "" when not known).
class MeasurementError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
  MeasurementError(const std::string& message, std::size_t line, std::string column)
      : std::invalid_argument(message), line_(line), column_(std::move(column)) {}
  std::size_t line() const { return line_; }
  const std::string& column() const { return column_; }

 private:
  std::size_t line_ = 0;
  std::string column_;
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

// Checks and converts, by the one set of rules of every measured dataset (CSV files and JSON
// rows alike): `aor_deg` and one of `rpm` / `froude` are required; `mu_s`, `mu_r` unless
// defaulted; `aor_sd_deg` and `drum_diameter_m` optional. Every value must be finite and in its
// quantity's range (quantities/input_ranges.hpp: aor_deg (0, 90), rpm [0.1, 200], froude
// [0.0001, 1), mu_s and mu_r [0, 10], aor_sd_deg [0.01, 45], drum_diameter_m [0.01, 10]). When
// both rpm and froude are given they must agree within 0.1 % (of Fr, at least of 0.001). Throws
// MeasurementError naming the column and line.
MeasurementSet measurements_from_columns(const MeasurementColumns& columns,
                                         const MeasurementDefaults& defaults = {});

// The set without the given rows (1-based, in any order; rows beyond the set are ignored):
// observations, labels and source lines alike.
MeasurementSet without_rows(const MeasurementSet& set, const std::vector<std::size_t>& rows);

// True when every row has the same value of the variable (relative spread below 1e-12).
bool is_constant(const std::vector<double>& values);

}  // namespace repose::model
