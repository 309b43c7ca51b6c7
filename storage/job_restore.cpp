// JobQueue::restore_done (storage/job_queue.hpp): finished runs restored from an export, each as a
// done job with its result, in one transaction.
#include "storage/job_queue.hpp"
#include "storage/job_table.hpp"
#include "storage/results.hpp"

namespace repose::storage {

std::vector<std::optional<std::int64_t>> JobQueue::restore_done(const std::vector<Restored>& runs) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    ResultInserter inserter(db);
    std::vector<std::optional<std::int64_t>> ids;
    ids.reserve(runs.size());
    for (const Restored& run : runs) {
      if (!run.job) {
        ids.emplace_back(inserter.insert(run.result));
        continue;
      }
      const Inserted job = insert_job_row(db, *run.job, false);
      if (!job.created) {
        ids.emplace_back(std::nullopt);
        continue;
      }
      ResultRecord result = run.result;
      result.job_id = job.job.id;
      ids.emplace_back(inserter.insert(result));
      move_job(db, job.job.id, JobStatus::kRunning);  // along the table's edges: queued, running,
      move_job(db, job.job.id, JobStatus::kDone);     // done
    }
    tx.commit();
    return ids;
  });
}

}  // namespace repose::storage
