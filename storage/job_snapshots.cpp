#include "storage/job_snapshots.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace repose::storage {
namespace {

// The four arrays one after the other, as the table's BLOB holds them.
std::string pack(const JobSnapshot& s) {
  const std::size_t n = s.size();
  std::string bytes(4 * n * sizeof(float), '\0');
  char* out = bytes.data();
  for (const std::vector<float>* column : {&s.x_m, &s.z_m, &s.radius_m, &s.speed_m_s}) {
    std::memcpy(out, column->data(), n * sizeof(float));
    out += n * sizeof(float);
  }
  return bytes;
}

void unpack(const std::string& bytes, std::size_t n, JobSnapshot* s) {
  if (bytes.size() != 4 * n * sizeof(float))
    throw std::runtime_error("job_snapshots: a BLOB of " + std::to_string(bytes.size()) +
                             " bytes does not hold " + std::to_string(n) + " particles");
  const char* in = bytes.data();
  for (std::vector<float>* column : {&s->x_m, &s->z_m, &s->radius_m, &s->speed_m_s}) {
    column->resize(n);
    std::memcpy(column->data(), in, n * sizeof(float));
    in += n * sizeof(float);
  }
}

}  // namespace

void JobSnapshots::put(std::int64_t job_id, const JobSnapshot& snapshot) {
  const std::size_t n = snapshot.size();
  if (snapshot.x_m.size() != n || snapshot.z_m.size() != n || snapshot.speed_m_s.size() != n)
    throw std::invalid_argument("job snapshot: x_m, z_m, radius_m and speed_m_s differ in length");
  const std::string bytes = pack(snapshot);
  db_.with([&](Connection& db) {
    Statement q(db.handle(),
                sql_now("INSERT INTO job_snapshots (job_id, t_s, drum_diameter_m, n_particles, "
                        "particles, updated_at) VALUES (?1, ?2, ?3, ?4, ?5, $NOW) "
                        "ON CONFLICT (job_id) DO UPDATE SET t_s = excluded.t_s, "
                        "drum_diameter_m = excluded.drum_diameter_m, "
                        "n_particles = excluded.n_particles, particles = excluded.particles, "
                        "updated_at = excluded.updated_at"));
    q.bind(1, job_id)
        .bind(2, snapshot.t_s)
        .bind(3, snapshot.drum_diameter_m)
        .bind(4, static_cast<std::int64_t>(n))
        .bind_blob(5, bytes);
    q.run();
  });
}

std::optional<JobSnapshot> JobSnapshots::latest(std::int64_t job_id) {
  return db_.read([&](Connection& db) -> std::optional<JobSnapshot> {
    Statement q(db.handle(),
                "SELECT t_s, drum_diameter_m, n_particles, particles FROM job_snapshots "
                "WHERE job_id = ?1");
    q.bind(1, job_id);
    if (!q.step()) return std::nullopt;
    JobSnapshot s;
    s.t_s = q.column_double(0);
    s.drum_diameter_m = q.column_double(1);
    unpack(q.column_blob(3), static_cast<std::size_t>(q.column_int(2)), &s);
    return s;
  });
}

}  // namespace repose::storage
