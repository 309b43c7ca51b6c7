#include "storage/flow_store.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <system_error>
#include <vector>

#include "storage/flow_file.hpp"

namespace repose::storage {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPrefix = "job-";
constexpr std::string_view kSuffix = ".flow";

}  // namespace

std::optional<std::int64_t> FlowStore::job_of_file(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  if (name.size() <= kPrefix.size() + kSuffix.size() || !name.starts_with(kPrefix) ||
      !name.ends_with(kSuffix))
    return std::nullopt;
  const char* first = name.data() + kPrefix.size();
  const char* last = name.data() + name.size() - kSuffix.size();
  std::int64_t id = 0;
  const auto [end, ec] = std::from_chars(first, last, id);
  if (ec != std::errc() || end != last || id <= 0) return std::nullopt;
  return id;
}

std::string FlowStore::path_of(const std::string& branch, std::int64_t job_id) const {
  const std::string name = std::string(kPrefix) + std::to_string(job_id) + std::string(kSuffix);
  return (fs::path(dir_) / branch / name).string();
}

std::optional<FlowStore::Found> FlowStore::nearest(const std::string& branch,
                                                   const engine::FlowPoint& point) const {
  struct Candidate {
    double distance;
    std::int64_t job_id;
    std::string path;
  };
  std::vector<Candidate> candidates;
  std::error_code ec;
  for (fs::directory_iterator it(fs::path(dir_) / branch, ec), end; !ec && it != end;
       it.increment(ec)) {
    const auto id = job_of_file(it->path().string());
    if (!id) continue;
    std::string error;
    const auto header = read_flow_header(it->path().string(), &error);
    if (!header) continue;
    const double d = engine::flow_distance({header->mu_s, header->mu_r, header->rpm}, point);
    candidates.push_back({d, *id, it->path().string()});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.job_id < b.job_id;
  });
  for (Candidate& c : candidates) {
    std::string error;
    if (auto flow = read_flow_state(c.path, &error)) {
      return Found{c.job_id, c.distance, c.path, std::move(*flow)};
    }
  }
  return std::nullopt;
}

bool FlowStore::store(const std::string& branch, std::int64_t job_id,
                      const engine::FlowState& flow) const {
  // write_flow_state makes the branch's folder when it is the first of its branch.
  return write_flow_state(path_of(branch, job_id), flow);
}

}  // namespace repose::storage
