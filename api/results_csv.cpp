#include "api/results_csv.hpp"

#include <cmath>
#include <sstream>

#include "quantities/input_ranges.hpp"

namespace repose::api {
namespace {

// Every numeric column's range is its quantity's (quantities/input_ranges.hpp), as in a job
// spec, a prediction and a calibration.
using Rule = quantities::InputRange;
constexpr Rule kRules[] = {quantities::kRpm,          quantities::kFroude, quantities::kMuS,
                           quantities::kMuR,          quantities::kAorDeg, quantities::kAorSdDeg,
                           quantities::kDrumDiameterM};


double checked(const CsvTable& t, std::size_t row, int col, const Rule& r) {
  const double v = t.number(row, static_cast<std::size_t>(col));
  if (!r.contains(v)) {
    throw CsvError(t.line(row), static_cast<std::size_t>(col) + 1, std::string(r.name),
                   quantities::out_of_range_message(r.name, v, r));
  }
  return v;
}

}  // namespace

ResultsCsv parse_results_csv(std::string_view text, ResultsKind kind) {
  std::map<std::string, ColumnType, std::less<>> declared;
  for (const Rule& r : kRules) declared[std::string(r.name)] = ColumnType::kNumber;
  for (const char* name : kIdentityColumns) declared[name] = ColumnType::kLabel;
  const CsvTable t = CsvTable::parse(text, declared);
  auto col = [&](const char* name) { return t.index(name); };
  const int c_rpm = col("rpm"), c_fr = col("froude"), c_s = col("mu_s"), c_r = col("mu_r"),
            c_aor = col("aor_deg"), c_sd = col("aor_sd_deg"), c_d = col("drum_diameter_m");
  auto missing = [&](const std::string& what) {
    throw CsvError(
        1, 0, "", "missing column " + what + "; the header has: " + [&] {
          std::string h;
          for (const auto& n : t.names()) h += (h.empty() ? "" : ",") + n;
          return h;
        }());
  };
  if (c_rpm < 0 && c_fr < 0) missing("'rpm' (or 'froude')");
  if (c_aor < 0) missing("'aor_deg'");
  if (kind == ResultsKind::kResults) {
    if (c_s < 0) missing("'mu_s'");
    if (c_r < 0) missing("'mu_r'");
  }
  if (t.rows() == 0) throw CsvError(1, 0, "", "no data rows after the header");

  const auto rule = [](const char* name) -> const Rule& {
    for (const Rule& r : kRules)
      if (r.name == name) return r;
    return kRules[0];
  };
  ResultsCsv out;
  out.has_sd = c_sd >= 0;
  std::vector<int> cov_cols;
  for (std::size_t c = 0; c < t.columns(); ++c) {
    if (declared.count(t.names()[c]) || t.type(c) != ColumnType::kNumber) continue;
    cov_cols.push_back(static_cast<int>(c));
    out.covariates.push_back(t.names()[c]);
  }
  out.observations.reserve(t.rows());
  for (std::size_t row = 0; row < t.rows(); ++row) {
    model::Observation o;
    o.drum_diameter_m =
        c_d >= 0 ? checked(t, row, c_d, rule("drum_diameter_m")) : model::kPaperDrumDiameterM;
    if (c_fr >= 0) {
      o.froude = checked(t, row, c_fr, rule("froude"));
      if (c_rpm >= 0) {
        const double rpm = checked(t, row, c_rpm, rule("rpm"));
        const double fr = model::froude_from_rpm(rpm, o.drum_diameter_m);
        if (std::abs(fr - o.froude) > 0.005 * fr + 1e-4) {
          std::ostringstream s;
          s << "froude " << o.froude << " disagrees with rpm " << rpm << " (Fr " << fr
            << " for D = " << o.drum_diameter_m << " m); give one of them";
          throw CsvError(t.line(row), static_cast<std::size_t>(c_fr) + 1, "froude", s.str());
        }
      }
    } else {
      o.froude = model::froude_from_rpm(checked(t, row, c_rpm, rule("rpm")), o.drum_diameter_m);
    }
    if (c_s >= 0) o.mu_s = checked(t, row, c_s, rule("mu_s"));
    if (c_r >= 0) o.mu_r = checked(t, row, c_r, rule("mu_r"));
    o.aor_deg = checked(t, row, c_aor, rule("aor_deg"));
    o.sd_deg = c_sd >= 0 ? checked(t, row, c_sd, rule("aor_sd_deg")) : 1.0;
    for (std::size_t k = 0; k < cov_cols.size(); ++k)
      o.covariates[out.covariates[k]] = t.number(row, static_cast<std::size_t>(cov_cols[k]));
    RowIdentity id;
    std::string* cells[] = {&id.seed, &id.warm_start, &id.spec_hash, &id.engine_version};
    for (std::size_t k = 0; k < std::size(kIdentityColumns); ++k) {
      if (const int c = t.index(kIdentityColumns[k]); c >= 0)
        *cells[k] = t.label(row, static_cast<std::size_t>(c));
    }
    if (c_rpm >= 0) id.rpm = t.number(row, static_cast<std::size_t>(c_rpm));
    out.identities.push_back(std::move(id));
    out.observations.push_back(std::move(o));
    out.lines.push_back(t.line(row));
  }
  return out;
}

std::string results_csv_format() {
  const auto rule = [](const char* name) {
    for (const Rule& r : kRules)
      if (r.name == name) return std::string(name) + " " + r.text();
    return std::string(name);
  };
  std::ostringstream drum;
  drum << model::kPaperDrumDiameterM;
  return "A header row, then one row per observation. Columns: " + rule("rpm") + " or " +
         rule("froude") + " (one is required; both must agree), " + rule("mu_s") + ", " +
         rule("mu_r") + ", " + rule("aor_deg") + " (all required), " + rule("aor_sd_deg") +
         " (optional), " + rule("drum_diameter_m") + " (optional, default " + drum.str() +
         "). Every other numeric column is a covariate; text columns "
         "(e.g. source, preset) are ignored.";
}

}  // namespace repose::api
