// BedCache: settled beds on disk, one binary file per fill_key in a directory, so that a sweep
// fills and settles once and branches every friction and speed from the same bed. Writes go to a
// temporary file renamed into place, so readers never see half a bed. Safe to use from several
// threads and processes at once (the last writer of a key wins; all writers write equal beds).
#pragma once

#include <optional>
#include <string>

#include "engine/drum/settled_bed.hpp"

namespace repose::storage {

class BedCache {
 public:
  explicit BedCache(std::string directory) : dir_(std::move(directory)) {}

  // The bed stored under key, if any and readable (a corrupt file is ignored).
  std::optional<engine::SettledBed> load(const std::string& fill_key) const;
  // Stores bed under bed.fill_key; returns false (and leaves no partial file) on I/O errors.
  bool store(const engine::SettledBed& bed) const;

  const std::string& directory() const { return dir_; }

 private:
  std::string path_of(const std::string& key) const;
  std::string dir_;
};

}  // namespace repose::storage
