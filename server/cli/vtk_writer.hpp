// ParaView output of particle snapshots: one XML PolyData file (.vtp) per snapshot with points,
// radius, velocity and angular velocity, and a .pvd collection indexing them by time.
// One writer per output directory; not thread-safe.
#pragma once

#include <string>
#include <vector>

#include "engine/drum/control.hpp"

namespace repose::cli {

class VtkWriter {
 public:
  explicit VtkWriter(std::string directory) : dir_(std::move(directory)) {}
  // Writes snapshot_NNNNN.vtp; returns false on I/O errors.
  bool write(const engine::ParticleSnapshot& snap);
  // Writes particles.pvd listing every snapshot written so far.
  bool finish() const;

 private:
  std::string dir_;
  std::vector<std::pair<double, std::string>> files_;
};

}  // namespace repose::cli
