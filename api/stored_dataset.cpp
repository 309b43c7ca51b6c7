#include "api/stored_dataset.hpp"

#include "api/error.hpp"
#include "api/query.hpp"
#include "model/measurements_csv.hpp"
#include "quantities/input_ranges.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// {"rows":[{column: number | string, ...}, ...], "mu_s"?, "mu_r"?, "drum_diameter_m"?}: every row
// has the same keys; numbers make numeric columns, strings label columns.
model::MeasurementSet measurements_from_json(const json& body) {
  if (!body.contains("rows") || !body.at("rows").is_array() || body.at("rows").empty())
    throw ApiError(400, "bad_request", "rows must be a non-empty array of objects", "rows");
  const json& rows = body.at("rows");
  model::MeasurementColumns c;
  const json& first = rows.at(0);
  if (!first.is_object()) throw ApiError(400, "bad_request", "rows[0] is not an object", "rows");
  for (const auto& [key, value] : first.items()) {
    if (value.is_number()) {
      c.numeric_names.push_back(key);
      c.numeric.emplace_back();
    } else if (value.is_string()) {
      c.label_names.push_back(key);
      c.labels.emplace_back();
    } else {
      throw ApiError(400, "bad_request", "rows[0]." + key + " must be a number or a string", key);
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& row = rows[i];
    const std::string where = "rows[" + std::to_string(i) + "]";
    if (!row.is_object() || row.size() != first.size())
      throw ApiError(400, "bad_request", where + " must have the same fields as rows[0]", where);
    for (std::size_t j = 0; j < c.numeric_names.size(); ++j) {
      const auto it = row.find(c.numeric_names[j]);
      if (it == row.end() || !it->is_number())
        throw ApiError(400, "bad_request", where + "." + c.numeric_names[j] + " must be a number",
                       c.numeric_names[j]);
      c.numeric[j].push_back(it->get<double>());
    }
    for (std::size_t j = 0; j < c.label_names.size(); ++j) {
      const auto it = row.find(c.label_names[j]);
      if (it == row.end() || !it->is_string())
        throw ApiError(400, "bad_request", where + "." + c.label_names[j] + " must be a string",
                       c.label_names[j]);
      c.labels[j].push_back(it->get<std::string>());
    }
    c.source_line.push_back(i + 1);  // 1-based row number in messages
  }
  model::MeasurementDefaults d;
  d.mu_s = json_optional_double(body, default_mu_s_field());
  d.mu_r = json_optional_double(body, default_mu_r_field());
  if (auto v = json_optional_double(body, default_diameter_field())) d.drum_diameter_m = *v;
  return model::measurements_from_columns(c, d);
}

}  // namespace

const ParamDoc& default_mu_s_field() {
  static const ParamDoc p = quantity_param(quantities::kMuS, false,
                                           "sliding friction of every row without a mu_s column");
  return p;
}
const ParamDoc& default_mu_r_field() {
  static const ParamDoc p = quantity_param(quantities::kMuR, false,
                                           "rolling friction of every row without a mu_r column");
  return p;
}
const ParamDoc& default_diameter_field() {
  static const ParamDoc p = [] {
    ParamDoc d = quantity_param(quantities::kDrumDiameterM, false,
                                "drum diameter of every row without such a column, m");
    d.fallback = model::kPaperDrumDiameterM;
    return d;
  }();
  return p;
}

model::MeasurementSet parse_dataset(const std::string& format, const std::string& body) {
  try {
    if (format == "csv") return model::parse_measurements_csv(body);
    json j = parse_json_object(body);
    return measurements_from_json(j);
  } catch (const text::CsvError& e) {
    throw ApiError(400, "bad_csv", e.what(), e.column_name());
  } catch (const model::MeasurementError& e) {
    throw ApiError(400, "bad_measurements", e.what());
  }
}

StoredDataset load_dataset(service::App& app, const std::string& name, const char* field) {
  auto rec = service::find_dataset(app, name);
  if (!rec) throw ApiError(404, "not_found", "no dataset named '" + name + "'", field);
  StoredDataset l{*rec, parse_dataset(rec->format, rec->body)};
  l.set.name = name;
  return l;
}

}  // namespace repose::api
