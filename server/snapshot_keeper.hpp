// SnapshotKeeper: follows one run's particle snapshots (engine::ParticleSnapshot, offered after
// every AoR sample) for the dashboard's picture of the bed. Each one is copied into float arrays
// of the drum's cross-section (x, z; the axis runs along y), radius and speed (|v|, m/s), reusing
// the same buffers: a few thousand floats per sample, negligible beside the thousands of DEM
// steps between samples. take_due() hands out the newest one about every `interval_s` of
// simulated time, last() the newest of all (the run's end). Used on the run's thread only.
#pragma once

#include <optional>

#include "engine/drum/control.hpp"
#include "storage/records.hpp"

namespace repose::server {

class SnapshotKeeper {
 public:
  SnapshotKeeper(double drum_diameter_m, double interval_s);

  void offer(const engine::ParticleSnapshot& snapshot);
  // The newest snapshot when it is at least interval_s of simulated time newer than the one
  // taken before (the first one always), else nothing.
  std::optional<storage::JobSnapshot> take_due();
  // The newest snapshot, if any was offered.
  std::optional<storage::JobSnapshot> last() const;

 private:
  double interval_s_;
  storage::JobSnapshot latest_;
  bool have_ = false;
  std::optional<double> taken_t_s_;
};

}  // namespace repose::server
