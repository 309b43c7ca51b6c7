#include "storage/records.hpp"

#include <algorithm>

namespace repose::storage {

std::string_view to_string(JobStatus status) {
  switch (status) {
    case JobStatus::kQueued:
      return "queued";
    case JobStatus::kRunning:
      return "running";
    case JobStatus::kDone:
      return "done";
    case JobStatus::kFailed:
      return "failed";
    case JobStatus::kCancelled:
      return "cancelled";
  }
  return "queued";
}

std::optional<JobStatus> parse_job_status(std::string_view text) {
  for (JobStatus s : all_job_statuses()) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

const std::vector<JobStatus>& all_job_statuses() {
  static const std::vector<JobStatus> kAll = {JobStatus::kQueued, JobStatus::kRunning,
                                              JobStatus::kDone, JobStatus::kFailed,
                                              JobStatus::kCancelled};
  return kAll;
}

}  // namespace repose::storage
