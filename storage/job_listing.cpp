// JobQueue's listings (storage/job_queue.hpp): pages of jobs newest first, by status and label,
// by offset or by a cursor (the id to continue below), and the counts that go with them.
#include "storage/job_queue.hpp"
#include "storage/job_table.hpp"

namespace repose::storage {
namespace {

// The WHERE clause of `query`'s filters (status ?3, label ?4, cursor ?5), or "".
std::string where_of(const JobQuery& query) {
  std::string where;
  const auto add = [&](const char* condition) {
    where += where.empty() ? " WHERE " : " AND ";
    where += condition;
  };
  if (query.status) add("status = ?3");
  if (!query.label.empty()) add("label = ?4");
  if (query.before_id) add("id < ?5");
  return where;
}

void bind_filters(Statement& q, const JobQuery& query) {
  if (query.status) q.bind(3, names::name_of(*query.status));
  if (!query.label.empty()) q.bind(4, query.label);
  if (query.before_id) q.bind(5, *query.before_id);
}

}  // namespace

std::vector<JobRecord> JobQueue::list(std::optional<JobStatus> status, std::int64_t limit,
                                      std::int64_t offset) {
  JobQuery query;
  query.status = status;
  query.limit = limit;
  query.offset = offset;
  return list(query);
}

std::vector<JobRecord> JobQueue::list(const JobQuery& query) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(), std::string("SELECT ") + kJobColumns + " FROM jobs" +
                                 where_of(query) + " ORDER BY id DESC LIMIT ?1 OFFSET ?2");
    q.bind(1, query.limit).bind(2, query.offset);
    bind_filters(q, query);
    std::vector<JobRecord> out;
    while (q.step()) out.push_back(read_job(q));
    return out;
  });
}

std::int64_t JobQueue::count(const JobQuery& query) {
  JobQuery all = query;
  all.before_id.reset();
  return db_.read([&](Connection& db) {
    Statement q(db.handle(), "SELECT COUNT(*) FROM jobs" + where_of(all));
    bind_filters(q, all);
    return q.step() ? q.column_int(0) : std::int64_t{0};
  });
}

std::map<JobStatus, std::int64_t> JobQueue::count_by_status() {
  return db_.read([&](Connection& db) {
    std::map<JobStatus, std::int64_t> out;
    for (JobStatus s : names::all_values<JobStatus>()) out[s] = 0;
    Statement q(db.handle(), "SELECT status, COUNT(*) FROM jobs GROUP BY status");
    while (q.step()) {
      if (auto s = names::parse<JobStatus>(q.column_text(0))) out[*s] = q.column_int(1);
    }
    return out;
  });
}

}  // namespace repose::storage
