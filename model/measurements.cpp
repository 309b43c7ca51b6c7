#include "model/measurements.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "quantities/input_ranges.hpp"

namespace repose::model {
namespace {

constexpr const char* kModelColumns[] = {"rpm",  "froude", "aor_deg",        "aor_sd_deg",
                                         "mu_s", "mu_r",   "drum_diameter_m"};

std::string where(const std::string& column, std::size_t line) {
  std::ostringstream s;
  s << "column '" << column << "', line " << line;
  return s.str();
}

const std::vector<double>* find_column(const MeasurementColumns& c, const std::string& name) {
  for (std::size_t i = 0; i < c.numeric_names.size(); ++i)
    if (c.numeric_names[i] == name) return &c.numeric[i];
  return nullptr;
}

bool is_label(const MeasurementColumns& c, const std::string& name) {
  return std::find(c.label_names.begin(), c.label_names.end(), name) != c.label_names.end();
}

// A required-or-optional model column must be numeric: a label column of that name is an error.
const std::vector<double>* model_column(const MeasurementColumns& c, const std::string& name) {
  if (is_label(c, name))
    throw MeasurementError("column '" + name + "' must be numeric but holds text");
  return find_column(c, name);
}

}  // namespace

bool is_model_column(const std::string& name) {
  return std::find(std::begin(kModelColumns), std::end(kModelColumns), name) !=
         std::end(kModelColumns);
}

bool is_constant(const std::vector<double>& values) {
  if (values.empty()) return true;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return *hi - *lo <= 1e-12 * std::max(1.0, std::max(std::abs(*lo), std::abs(*hi)));
}

std::vector<double> MeasurementSet::values(const std::string& variable_name) const {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const Observation& o : rows) {
    const auto v = variable(o, variable_name);
    if (!v) throw MeasurementError("dataset has no variable '" + variable_name + "'");
    out.push_back(*v);
  }
  return out;
}

MeasurementSet measurements_from_columns(const MeasurementColumns& c,
                                         const MeasurementDefaults& defaults) {
  if (c.numeric_names.size() != c.numeric.size() || c.label_names.size() != c.labels.size())
    throw MeasurementError("measurement columns: names and data do not match");
  std::size_t n = 0;
  if (!c.numeric.empty())
    n = c.numeric.front().size();
  else if (!c.labels.empty())
    n = c.labels.front().size();
  for (const auto& col : c.numeric)
    if (col.size() != n) throw MeasurementError("measurement columns have different lengths");
  for (const auto& col : c.labels)
    if (col.size() != n) throw MeasurementError("measurement columns have different lengths");
  if (!c.source_line.empty() && c.source_line.size() != n)
    throw MeasurementError("measurement columns: source_line does not match the row count");
  auto line = [&](std::size_t i) { return c.source_line.empty() ? i + 2 : c.source_line[i]; };

  const auto* aor = model_column(c, "aor_deg");
  const auto* rpm = model_column(c, "rpm");
  const auto* froude = model_column(c, "froude");
  const auto* sd = model_column(c, "aor_sd_deg");
  const auto* mu_s = model_column(c, "mu_s");
  const auto* mu_r = model_column(c, "mu_r");
  const auto* diameter = model_column(c, "drum_diameter_m");
  if (!aor) throw MeasurementError("missing required column 'aor_deg'");
  if (!rpm && !froude) throw MeasurementError("missing required column 'rpm' (or 'froude')");
  if (!mu_s && !defaults.mu_s)
    throw MeasurementError("missing column 'mu_s' (give the column or an assumed mu_s value)");
  if (!mu_r && !defaults.mu_r)
    throw MeasurementError("missing column 'mu_r' (give the column or an assumed mu_r value)");
  if (n == 0) throw MeasurementError("the dataset has no rows");
  if (!(defaults.drum_diameter_m > 0.0))
    throw MeasurementError("drum_diameter_m default must be > 0");
  for (const std::optional<double>& v : {defaults.mu_s, defaults.mu_r})
    if (v && !(std::isfinite(*v) && *v >= 0.0))
      throw MeasurementError("assumed mu_s / mu_r must be finite and >= 0");

  // Every numeric cell finite, whatever the column.
  for (std::size_t j = 0; j < c.numeric.size(); ++j)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(c.numeric[j][i]))
        throw MeasurementError(
            where(c.numeric_names[j], line(i)) + ": value is not a finite number", line(i),
            c.numeric_names[j]);

  MeasurementSet set;
  set.sd_given = sd != nullptr;
  set.rpm_given = rpm != nullptr;
  for (std::size_t i = 0; i < n; ++i) set.source_line.push_back(line(i));
  for (const auto& name : c.numeric_names)
    if (!is_model_column(name)) set.covariates.push_back(name);
  for (std::size_t j = 0; j < c.labels.size(); ++j) set.labels[c.label_names[j]] = c.labels[j];

  set.rows.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Observation& o = set.rows[i];
    // Each column's range is its quantity's (quantities/input_ranges.hpp), as everywhere.
    auto check = [&](const quantities::InputRange& q, double v) {
      if (!q.contains(v))
        throw MeasurementError(where(std::string(q.name), line(i)) + ": " +
                                   quantities::out_of_range_message(q.name, v, q),
                               line(i), std::string(q.name));
    };
    o.aor_deg = (*aor)[i];
    check(quantities::kAorDeg, o.aor_deg);
    o.drum_diameter_m = diameter ? (*diameter)[i] : defaults.drum_diameter_m;
    check(quantities::kDrumDiameterM, o.drum_diameter_m);
    if (rpm) check(quantities::kRpm, (*rpm)[i]);
    if (froude) {
      o.froude = (*froude)[i];
      check(quantities::kFroude, o.froude);
      if (rpm) {
        const double from_rpm = froude_from_rpm((*rpm)[i], o.drum_diameter_m);
        if (std::abs(from_rpm - o.froude) > 1e-3 * std::max(o.froude, 1e-3)) {
          std::ostringstream s;
          s << where("rpm", line(i)) << ": rpm = " << (*rpm)[i]
            << " disagrees with the froude column (Fr = sqrt(w^2 D / (2 g)) = " << from_rpm
            << ", not " << o.froude << "); give one of them";
          throw MeasurementError(s.str(), line(i), "rpm");
        }
      }
    } else {
      o.froude = froude_from_rpm((*rpm)[i], o.drum_diameter_m);
    }
    if (rpm) o.rpm = (*rpm)[i];
    o.mu_s = mu_s ? (*mu_s)[i] : *defaults.mu_s;
    check(quantities::kMuS, o.mu_s);
    o.mu_r = mu_r ? (*mu_r)[i] : *defaults.mu_r;
    check(quantities::kMuR, o.mu_r);
    o.sd_deg = sd ? (*sd)[i] : 1.0;
    if (sd) check(quantities::kAorSdDeg, o.sd_deg);
    for (std::size_t j = 0; j < c.numeric.size(); ++j)
      if (!is_model_column(c.numeric_names[j])) o.covariates[c.numeric_names[j]] = c.numeric[j][i];
  }
  return set;
}

MeasurementSet without_rows(const MeasurementSet& set, const std::vector<std::size_t>& rows) {
  std::vector<bool> drop(set.size(), false);
  for (std::size_t r : rows)
    if (r >= 1 && r <= set.size()) drop[r - 1] = true;
  MeasurementSet out = set;
  out.rows.clear();
  out.source_line.clear();
  for (auto& [name, values] : out.labels) values.clear();
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (drop[i]) continue;
    out.rows.push_back(set.rows[i]);
    if (i < set.source_line.size()) out.source_line.push_back(set.source_line[i]);
    for (auto& [name, values] : out.labels) {
      const auto& all = set.labels.find(name)->second;
      if (i < all.size()) values.push_back(all[i]);
    }
  }
  return out;
}

std::size_t distinct_count(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return static_cast<std::size_t>(std::unique(v.begin(), v.end()) - v.begin());
}

}  // namespace repose::model
