#include "service/jobs.hpp"

#include <cstdio>

#include "engine/drum/fill.hpp"
#include "engine/drum/time_step.hpp"
#include "service/error.hpp"

namespace repose::service {

void check_cost(const engine::DrumSpec& spec, double max_particle_steps, const std::string& where) {
  const double cost = engine::max_particle_steps(spec);
  if (cost <= max_particle_steps) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "this run may cost up to %.3g particle-steps (%lld particles), more than this "
                "server's limit of %.3g per job: shorten duration_s/max_duration_s or use fewer "
                "particles",
                cost, static_cast<long long>(engine::estimated_particles(spec)),
                max_particle_steps);
  throw Error(ErrorKind::kTooCostly, where + text, where + "duration_s");
}

Error key_reused(const IdempotencyKey& key) {
  return Error(ErrorKind::kKeyReused,
               "Idempotency-Key '" + key.key + "' came with another request before (keys are "
               "kept " + std::to_string(storage::kIdempotencyKeepHours) +
                   " h): a retry sends the same request, a new request a new key",
               "Idempotency-Key");
}

Submitted submit_job(App& app, const NewJob& job, bool force, const IdempotencyKey* key) {
  const auto inserted = app.store.jobs().insert(job, force, key);
  if (inserted.key == storage::KeyMatch::kOther) throw key_reused(*key);
  if (inserted.created && app.hooks.job_queued) app.hooks.job_queued();
  return {inserted.job, inserted.created, inserted.key == storage::KeyMatch::kSame};
}

namespace {

JobView view_of(App& app, const JobRecord& job) {
  JobView v{job, std::nullopt};
  if (job.status == JobStatus::kDone) v.result = app.store.results().for_job(job.id);
  return v;
}

}  // namespace

std::optional<JobView> find_job(App& app, std::int64_t id) {
  const auto job = app.store.jobs().get(id);
  if (!job) return std::nullopt;
  return view_of(app, *job);
}

JobPage list_jobs(App& app, const JobQuery& query) {
  JobPage page;
  JobQuery one_more = query;  // one beyond the page says whether another page follows
  one_more.limit = query.limit + 1;
  std::vector<JobRecord> jobs = app.store.jobs().list(one_more);
  const bool more = static_cast<std::int64_t>(jobs.size()) > query.limit;
  if (more) jobs.pop_back();
  for (const auto& job : jobs) page.jobs.push_back(view_of(app, job));
  if (more && !jobs.empty()) page.next_before_id = jobs.back().id;
  page.total = app.store.jobs().count(query);
  return page;
}

JobPage list_jobs(App& app, std::optional<JobStatus> status, std::int64_t limit,
                  std::int64_t offset) {
  JobQuery query;
  query.status = status;
  query.limit = limit;
  query.offset = offset;
  return list_jobs(app, query);
}

Series job_series(App& app, std::int64_t id) {
  return app.store.jobs().series(id);
}

std::optional<JobSnapshot> job_snapshot(App& app, std::int64_t id) {
  return app.store.snapshots().latest(id);
}

Cancelled cancel_job(App& app, std::int64_t id) {
  bool stopping = false;
  switch (app.store.jobs().request_cancel(id)) {
    case storage::JobQueue::CancelOutcome::kNotFound:
      throw Error(ErrorKind::kNotFound, "no job " + std::to_string(id), "id");
    case storage::JobQueue::CancelOutcome::kAlreadyFinished:
      throw Error(ErrorKind::kConflict, "job " + std::to_string(id) + " has already finished",
                  "id");
    case storage::JobQueue::CancelOutcome::kRequested:
      if (app.hooks.cancel_running) app.hooks.cancel_running(id);
      stopping = true;
      break;
    case storage::JobQueue::CancelOutcome::kCancelled:
      break;
  }
  return {*app.store.jobs().get(id), stopping};
}

}  // namespace repose::service
