#include "api/result_routes.hpp"

#include <cstdio>

#include "api/error.hpp"
#include "api/job_json.hpp"
#include "api/json_response.hpp"
#include "api/query.hpp"
#include "api/results_csv.hpp"
#include "engine/drum_spec.hpp"

namespace repose::api {
namespace {

constexpr std::int64_t kMaxResultsPage = 100000;

std::string preset_param(const Request& request, bool required) {
  auto it = request.query.find("preset");
  if (it == request.query.end()) {
    if (required) throw ApiError(400, "bad_request", "missing query parameter preset", "preset");
    return {};
  }
  for (const auto& name : engine::preset_names()) {
    if (name == it->second) return it->second;
  }
  throw ApiError(422, "out_of_range", "preset must be one of paper, quick, tiny", "preset");
}

Response get_results(ServiceContext& ctx, const Request& request) {
  check_query_names(request, {"preset", "limit", "offset", "format"});
  const std::string preset = preset_param(request, false);
  const std::int64_t limit = query_int(request, "limit", 1000, 1, kMaxResultsPage);
  const std::int64_t offset = query_int(request, "offset", 0, 0, INT64_MAX / 2);
  bool csv = wants_csv(request.accept);
  if (auto it = request.query.find("format"); it != request.query.end()) {
    if (it->second != "csv" && it->second != "json") {
      throw ApiError(422, "out_of_range", "format must be csv or json", "format");
    }
    csv = it->second == "csv";
  }
  const auto results = ctx.store.list_results(preset, limit, offset);
  Response r;
  if (csv) {
    r.content_type = "text/csv";
    r.body = results_to_csv(results);
    return r;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& result : results) list.push_back(result_to_json(result));
  return json_response(200, {{"results", list},
                             {"total", ctx.store.count_results(preset)},
                             {"limit", limit},
                             {"offset", offset}});
}

Response import_results(ServiceContext& ctx, const Request& request) {
  check_query_names(request, {"preset", "source"});
  const std::string preset = preset_param(request, true);
  auto src = request.query.find("source");
  const std::string source =
      src == request.query.end() ? "external" : checked_label(src->second, "source");
  ResultsCsv csv;
  try {
    csv = parse_results_csv(request.body, ResultsKind::kResults);
  } catch (const CsvError& e) {
    throw ApiError(400, "bad_csv", e.what(), e.column_name());
  }
  std::vector<storage::ResultRecord> records;
  for (const auto& o : csv.observations) {
    storage::ResultRecord r;
    r.source = "import:" + source;
    r.preset = preset;
    r.mu_s = o.mu_s;
    r.mu_r = o.mu_r;
    r.drum_diameter_m = o.drum_diameter_m;
    r.rpm = model::rpm_from_froude(o.froude, o.drum_diameter_m);
    r.aor_mean_deg = o.aor_deg;
    r.aor_std_deg = csv.has_sd ? o.sd_deg : 0.0;
    r.steady = true;
    r.engine_version = "import:" + source;
    r.contact_law = "external";
    records.push_back(r);
  }
  const auto ids = ctx.store.insert_results(records);
  if (ctx.hooks.results_landed) ctx.hooks.results_landed(preset);
  return json_response(
      200,
      {{"imported", ids.size()}, {"ids", ids}, {"preset", preset}, {"source", "import:" + source}});
}

}  // namespace

std::string results_to_csv(const std::vector<storage::ResultRecord>& results) {
  std::string out = "source,preset,rpm,mu_s,mu_r,aor_deg,aor_sd_deg,drum_diameter_m\n";
  char line[256];
  for (const auto& r : results) {
    std::snprintf(line, sizeof line, ",%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", r.rpm, r.mu_s,
                  r.mu_r, r.aor_mean_deg, r.aor_std_deg > 0 ? r.aor_std_deg : 0.1,
                  r.drum_diameter_m);
    out += r.source + "," + r.preset + line;
  }
  return out;
}

void add_result_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  router.add({"GET",
              "/v1/results",
              [c](const Request& r) { return get_results(*c, r); },
              {"Steady-state results, oldest first (CSV with Accept: text/csv or format=csv)",
               {{"preset", "string", false, "paper|quick|tiny"},
                {"limit", "integer", false, "1..100000, default 1000"},
                {"offset", "integer", false, "default 0"},
                {"format", "string", false, "json|csv"}},
               "",
               {200, 422},
               {"application/json", "text/csv"}}});
  router.add({"POST",
              "/v1/results/import",
              [c](const Request& r) { return import_results(*c, r); },
              {"Import results computed elsewhere (CSV in the `repose fit` format)",
               {{"preset", "string", true, "fidelity the results belong to: paper|quick|tiny"},
                {"source", "string", false, "tag, e.g. mercurydpm (stored as import:<tag>)"}},
               "text/csv",
               {200, 400, 422}},
              true});
}

}  // namespace repose::api
