// The schemas of the job, sweep and result bodies (api/job_json.cpp, api/job_routes.cpp,
// api/result_routes.cpp write them).
#include "api/json_schema.hpp"
#include "api/openapi_schemas.hpp"
#include "engine/drum/spec.hpp"
#include "service/jobs.hpp"  // the job and result records

namespace repose::api {
namespace {

using namespace schema;

Json fraction(const std::string& description) {
  Json s = number(description);
  s["minimum"] = 0;
  s["maximum"] = 1;
  return s;
}

Json ids(const std::string& description) {
  return array(integer(), description);
}

Json job() {
  const Json inputs = object({{"mu_s", number()},
                              {"mu_r", number()},
                              {"rpm", number()},
                              {"drum_diameter_m", number()},
                              {"seed", integer()}});
  return object(
      {{"id", integer()},
       {"status", one_of_strings(names::all_names<storage::JobStatus>())},
       {"preset", one_of_strings(engine::preset_names())},
       {"spec_hash", string("hash of the resolved spec: identical specs share it")},
       {"progress", fraction("share of the expected run done")},
       {"eta_s", nullable(number("seconds to the expected end, while queued or running"))},
       {"phase", nullable(one_of_strings({"pending", "fill", "settle", "rotate"},
                                         "while running; pending: its executor holds it for "
                                         "resources (Slurm PENDING)"))},
       {"current_aor_deg", nullable(number("the latest instantaneous AoR while running"))},
       {"steady", boolean("the AoR has become steady")},
       {"attempts", integer("runs interrupted by a server exit or lost by the executor")},
       {"executor_ref",
        nullable(string("where it runs outside the daemon while running: slurm:<Slurm job id>"))},
       {"warm_start",
        boolean("rotates on from the flowing state of the nearest finished warm-start job of "
                "its branch (result.warm_start_job_id), when there is one")},
       {"cancel_requested", boolean()},
       {"label", nullable(string("the campaign label it was posted with (the first post's, when "
                                 "an identical job answered a later one)"))},
       {"error", nullable(string("why the job failed"))},
       {"created_at", timestamp()},
       {"started_at", nullable(timestamp())},
       {"finished_at", nullable(timestamp())},
       {"updated_at", timestamp()},
       {"spec", ref("ResolvedSpec")},
       {"inputs", described(inputs, "the spec values that tell the jobs of a sweep apart")},
       {"result", described(ref("Result"), "when done")},
       {"created", boolean("POST /v1/jobs only: false when an identical job existed")},
       {"replayed", boolean("POST /v1/jobs with an Idempotency-Key only: true when the key's "
                            "first post answered this job")}},
      {"result", "created", "replayed"});
}

Json result() {
  return object({{"id", integer()},
                 {"job_id", nullable(integer("the job that computed it; null when imported"))},
                 {"source", string("engine, or import:<source>")},
                 {"preset", one_of_strings(engine::preset_names())},
                 {"mu_s", number()},
                 {"mu_r", number()},
                 {"rpm", number()},
                 {"drum_diameter_m", number()},
                 {"aor_mean_deg", number("steady-state mean dynamic AoR")},
                 {"aor_std_deg", number("the series' standard deviation over the steady window")},
                 {"aor_sd_deg",
                  nullable(number("the error of aor_mean_deg, which the refit weights by: for an "
                                  "engine run the standard error from the steady window's "
                                  "autocorrelation (about the seed-to-seed scatter of the "
                                  "mean), for an import the stated aor_sd_deg"))},
                 {"steady_from_s", nullable(number())},
                 {"steady_to_s", nullable(number())},
                 {"steady", boolean()},
                 {"n_particles", nullable(integer())},
                 {"wall_time_s", nullable(number())},
                 {"particle_steps_per_s", nullable(number())},
                 {"warm_start_job_id",
                  nullable(integer("the job whose flowing state this run rotated on from; null "
                                   "when it started from the bed at rest"))},
                 {"engine_version", string("the version that computed it, or the import tag")},
                 {"contact_law", string()},
                 {"created_at", timestamp()}});
}

// A sweep's standing; `full` (GET /v1/sweeps/{id}) adds its job ids and the request as posted.
Json sweep(const Json& counts, bool full) {
  std::vector<std::pair<std::string, Json>> keys = {
      {"id", integer()},
      {"kind", string("grid, points, or the design's name")},
      {"created_at", timestamp()},
      {"total", integer("jobs in the sweep")},
      {"counts", counts},
      {"progress", fraction("finished jobs plus the running ones' progress, per job")},
      {"eta_s", nullable(number("seconds until every job has finished"))}};
  if (full) {
    keys.emplace_back("job_ids", ids("its jobs"));
    keys.emplace_back("request", Json{{"type", "object"}, {"description", "the sweep as posted"}});
  }
  return object(keys);
}

Json page(const char* key, const char* item) {
  return object({{key, array(ref(item))},
                 {"total", integer("matching items in all")},
                 {"limit", integer()},
                 {"offset", integer()},
                 {"next_cursor", nullable(string("the cursor of the next page (pass it as "
                                                 "cursor); null on the last page"))}});
}

}  // namespace

nlohmann::json job_schemas() {
  Json counts = map_of(integer(), "jobs per status (statuses with none are left out)");
  counts["propertyNames"] = one_of_strings(names::all_names<storage::JobStatus>());
  return {
      {"Job", job()},
      {"JobList", page("jobs", "Job")},
      {"Series", object({{"t_s", array(number(), "rotation time of each sample, s")},
                         {"aor_deg", array(number(), "instantaneous AoR of each sample")},
                         {"job_id", integer()},
                         {"status", one_of_strings(names::all_names<storage::JobStatus>())}})},
      {"Snapshot",
       object({{"job_id", integer()},
               {"status", one_of_strings(names::all_names<storage::JobStatus>())},
               {"t_s", nullable(number("rotation time of the state, s; null before the first"))},
               {"drum_diameter_m", nullable(number())},
               {"n_particles", integer()},
               {"particles",
                object({{"x_m", array(number(), "horizontal position from the axis, m")},
                        {"z_m", array(number(), "vertical position from the axis (up), m")},
                        {"radius_m", array(number())},
                        {"speed_m_s", array(number(), "translational speed, m/s")}})}})},
      {"SweepCreated", object({{"id", integer()},
                               {"kind", string("grid, or the design's name")},
                               {"created_at", timestamp()},
                               {"job_ids", ids("its jobs (existing identical jobs are reused)")},
                               {"replayed", boolean("with an Idempotency-Key only: true when "
                                                    "the key's first post created this sweep")}},
                              {"replayed"})},
      {"Sweep", sweep(counts, true)},
      {"SweepList", object({{"sweeps", array(sweep(counts, false), "newest first")},
                            {"total", integer("sweeps stored in all")},
                            {"limit", integer()}})},
      {"Result", result()},
      {"ResultList", page("results", "Result")},
      {"ImportReport", object({{"imported", integer()},
                               {"ids", ids("the stored results")},
                               {"preset", one_of_strings(engine::preset_names())},
                               {"source", string("import:<source>")},
                               {"restored_jobs", integer("rows restored as done jobs (an export "
                                                         "with its identity)")},
                               {"already_present", integer("identified rows whose job exists "
                                                           "here: not stored again")},
                               {"not_restored",
                                array(object({{"line", integer("the CSV line")},
                                              {"why", string("why its identity did not match")}}),
                                      "identified rows stored as plain results (at most 20 "
                                      "listed)")}})}};
}

}  // namespace repose::api
