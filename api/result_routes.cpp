#include "api/result_routes.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>

#include "api/error.hpp"
#include "api/job_json.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/page_cursor.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "api/result_identity.hpp"
#include "engine/contact/model.hpp"
#include "engine/drum/spec.hpp"
#include "model/measurements_csv.hpp"
#include "service/log.hpp"
#include "service/results.hpp"

namespace repose::api {
namespace {

constexpr std::int64_t kMaxResultsPage = 100000;
constexpr std::size_t kMaxReasons = 20;  // rows an import answer says it could not restore

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The columns of the results CSV, written by GET /v1/results and read by the import; the
// identity columns (api/result_identity.hpp) follow them.
constexpr const char* kResultsCsvHeader =
    "source,preset,rpm,mu_s,mu_r,aor_deg,aor_sd_deg,drum_diameter_m";

// Appends ",v" with the shortest decimal that reads back to v exactly, so that an exported row
// re-resolves to the same spec (and hash) on import.
void append_csv_number(std::string* out, double v) {
  char text[32];
  *out += ',';
  out->append(text, std::to_chars(text, text + sizeof text, v).ptr);
}

// --- the query parameters the handlers read, and the OpenAPI document lists -------------------

const ParamDoc& list_preset_param() {
  static const ParamDoc p = preset_param_doc("only the results of this fidelity", std::nullopt);
  return p;
}
const ParamDoc& result_limit_param() {
  static const ParamDoc p = page_limit_param(kMaxResultsPage, 1000);
  return p;
}
const ParamDoc& result_offset_param() {
  static const ParamDoc p = page_offset_param("results to skip (oldest first)");
  return p;
}
const ParamDoc& result_cursor_param() {
  static const ParamDoc p = page_cursor_param("newer results");
  return p;
}
const ParamDoc& format_param() {
  static const ParamDoc p{.name = "format",
                          .description =
                              "the body's format (default: JSON, or CSV when Accept "
                              "names text/csv)",
                          .values = {"csv", "json"}};
  return p;
}
const std::vector<ParamDoc>& result_list_query() {
  static const std::vector<ParamDoc> q = {list_preset_param(), result_limit_param(),
                                          result_offset_param(), result_cursor_param(),
                                          format_param()};
  return q;
}

const ParamDoc& import_preset_param() {
  static const ParamDoc p =
      preset_param_doc("the fidelity the results belong to", std::nullopt, true);
  return p;
}
const ParamDoc& source_param() {
  static const ParamDoc p{.name = "source",
                          .description = "where they come from, stored as import:<source>",
                          .fallback = "external",
                          .pattern = kLabelPattern};
  return p;
}
const std::vector<ParamDoc>& import_query() {
  static const std::vector<ParamDoc> q = {import_preset_param(), source_param()};
  return q;
}

Response get_results(service::App& app, const Request& request) {
  check_query_params(request, result_list_query());
  const std::string preset = param_string(request, list_preset_param()).value_or("");
  const std::int64_t limit = param_int(request, result_limit_param());
  const std::int64_t offset = param_int(request, result_offset_param());
  bool csv = wants_csv(request.accept);
  if (const auto format = param_string(request, format_param())) csv = *format == "csv";
  const auto after_id = param_cursor(request, result_cursor_param());
  const service::ResultPage page = service::list_results(app, preset, limit, offset, after_id);
  Response r;
  if (csv) {
    r.content_type = "text/csv";
    r.body = results_to_csv(page.results);
    return r;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& result : page.results) list.push_back(result_to_json(result));
  return json_response(200, {{"results", list},
                             {"total", page.total},
                             {"limit", limit},
                             {"offset", offset},
                             {"next_cursor", next_cursor_json(page.next_after_id)}});
}

Response import_results(service::App& app, const Request& request) {
  check_query_params(request, import_query());
  const std::string preset = *param_string(request, import_preset_param());
  const auto src = param_string(request, source_param());
  const std::string source =
      src ? checked_label(*src, source_param().name) : source_param().fallback.get<std::string>();
  const auto started = std::chrono::steady_clock::now();
  model::ResultsCsv csv;
  try {
    csv = model::parse_results_csv(request.body, model::ResultsKind::kResults);
  } catch (const text::CsvError& e) {
    throw ApiError(400, "bad_csv", e.what(), e.column_name());
  } catch (const model::MeasurementError& e) {
    throw ApiError(400, "bad_csv", e.what(), e.column());
  }
  if (csv.observations.size() > static_cast<std::size_t>(kMaxImportRows)) {
    throw ApiError(422, "too_many_rows",
                   std::to_string(csv.observations.size()) + " rows; one import holds at most " +
                       std::to_string(kMaxImportRows) + " (split the file)");
  }
  const double parse_ms = ms_since(started);
  std::vector<service::ResultRecord> records;
  std::vector<service::RestoredRun> restored;
  nlohmann::json not_restored = nlohmann::json::array();
  for (std::size_t i = 0; i < csv.observations.size(); ++i) {
    const model::Observation& o = csv.observations[i];
    service::ResultRecord r;
    r.source = "import:" + source;
    r.preset = preset;
    r.mu_s = o.mu_s;
    r.mu_r = o.mu_r;
    r.drum_diameter_m = o.drum_diameter_m;
    r.rpm = model::rpm_from_froude(o.froude, o.drum_diameter_m);
    r.aor_mean_deg = o.aor_deg;
    r.aor_std_deg = csv.has_sd ? o.sd_deg : 0.0;
    if (csv.has_sd) r.aor_sd_deg = o.sd_deg;  // the stated error of the mean: the fit's weight
    r.steady = true;
    r.engine_version = "import:" + source;
    r.contact_law = "external";
    // A row exported with its identity is restored as its done job, when it resolves to the same
    // spec here; else it is imported as a plain result and the answer says why.
    if (const model::RowIdentity& id = csv.identities[i]; !id.spec_hash.empty()) {
      r.contact_law = engine::contact_law_label();
      RestoredRun run = restore_run(preset, id, r);
      if (run.run) {
        restored.push_back(std::move(*run.run));
        continue;
      }
      r.contact_law = "external";
      if (not_restored.size() < kMaxReasons)
        not_restored.push_back({{"line", csv.lines[i]}, {"why", run.why_not}});
    }
    records.push_back(r);
  }
  // One transaction: every row or none.
  const auto storing = std::chrono::steady_clock::now();
  const service::Imported stored =
      service::import_results(app, preset, std::move(restored), std::move(records));
  char timing[96];
  std::snprintf(timing, sizeof timing, " rows parsed in %.1f ms, stored in %.1f ms", parse_ms,
                ms_since(storing));
  service::log_line("import " + preset + ": " + std::to_string(stored.ids.size()) + timing);
  return json_response(200, {{"imported", stored.ids.size()},
                             {"ids", stored.ids},
                             {"preset", preset},
                             {"source", "import:" + source},
                             {"restored_jobs", stored.restored_jobs},
                             {"already_present", stored.already_present},
                             {"not_restored", not_restored}});
}

}  // namespace

std::string results_to_csv(const std::vector<storage::ResultRecord>& results) {
  std::string out = std::string(kResultsCsvHeader) + "," + kIdentityCsvHeader + "\n";
  for (const auto& r : results) {
    out += r.source + "," + r.preset;
    for (double v : {r.rpm, r.mu_s, r.mu_r, r.aor_mean_deg,
                     model::fit_sd_deg(r.aor_sd_deg, r.aor_std_deg), r.drum_diameter_m})
      append_csv_number(&out, v);
    out += "," + identity_csv_cells(r) + "\n";
  }
  return out;
}

void add_result_routes(Router& router, service::App& app) {
  service::App* c = &app;
  const std::string columns = std::string(kResultsCsvHeader);
  router.add({"GET",
              "/v1/results",
              [c](const Request& r) { return get_results(*c, r); },
              {"Steady-state results, oldest first (CSV with Accept: text/csv or format=csv)",
               result_list_query(),
               "Pages by cursor (the JSON answer's next_cursor, null on the last page: pages do "
               "not shift as results arrive) or by offset.",
               {200, 422},
               {{"application/json", schema::ref("ResultList")},
                {"text/csv", schema::string("header " + columns +
                                            ", then one row per result; what `repose fit` and "
                                            "POST /v1/results/import read")}}}});
  router.add({"POST",
              "/v1/results/import",
              [c](const Request& r) { return import_results(*c, r); },
              {"Import results computed elsewhere (CSV in the `repose fit` format)",
               import_query(),
               "At most " + std::to_string(kMaxImportRows) +
                   " rows (422 too_many_rows) in a body of at most 1 MiB (413). Every row is "
                   "checked before any is stored, and all are stored in one transaction or "
                   "none; a refit of the preset follows.",
               {200, 422},
               {{"application/json", schema::ref("ImportReport")}},
               {{"text/csv", schema::string(model::measurements_csv_format())}}},
              true,
              true});
}

}  // namespace repose::api
