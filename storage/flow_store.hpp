// FlowStore: the flowing states that finished warm-start jobs ended in, one file per job in a
// folder per warm-start branch (spec::branch_key), so that a later job of the branch can rotate
// on from the nearest one (engine::flow_distance) instead of from its bed at rest. Files are
// written atomically (flow_file.hpp) and a damaged one is skipped. Safe to use from several
// threads and processes at once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "engine/drum/flow_state.hpp"

namespace repose::storage {

class FlowStore {
 public:
  explicit FlowStore(std::string directory) : dir_(std::move(directory)) {}

  struct Found {
    std::int64_t job_id = 0;  // the job that left the flow
    double distance = 0.0;    // flow_distance from it to the point asked for
    std::string path;         // its file
    engine::FlowState flow;
  };

  // The readable flow of `branch` nearest to `point` (ties: the earliest job), or nullopt when
  // the branch has none.
  std::optional<Found> nearest(const std::string& branch, const engine::FlowPoint& point) const;

  // Stores the flow job_id ended in (at path_of(branch, job_id)); false (and no partial file)
  // on I/O errors.
  bool store(const std::string& branch, std::int64_t job_id, const engine::FlowState& flow) const;

  // The file the flow of job_id is stored in: <directory>/<branch>/job-<id>.flow.
  std::string path_of(const std::string& branch, std::int64_t job_id) const;
  // The job a flow file of a store belongs to, from its name; nullopt for other names.
  static std::optional<std::int64_t> job_of_file(const std::string& path);

  const std::string& directory() const { return dir_; }

 private:
  std::string dir_;
};

}  // namespace repose::storage
