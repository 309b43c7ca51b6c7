#include "server/executor/run_dir.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace repose::server::run_dir {
namespace {

std::optional<std::string> read_text(const std::string& dir, const char* name) {
  std::ifstream in(std::filesystem::path(dir) / name, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<nlohmann::json> read_json(const std::string& dir, const char* name) {
  const auto text = read_text(dir, name);
  if (!text) return std::nullopt;
  auto doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return std::nullopt;
  return doc;
}

}  // namespace

bool write_atomically(const std::string& dir, const std::string& name, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target = fs::path(dir) / name;
  const fs::path tmp = fs::path(dir) / ("." + name + ".tmp." + std::to_string(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) fs::remove(tmp, ec);
  return !ec;
}

bool write_progress(const std::string& dir, const engine::RunProgress& p) {
  const nlohmann::json j = {{"phase", p.phase},
                            {"fraction", p.fraction},
                            {"eta_s", p.eta_s},
                            {"current_aor_deg", p.current_aor_deg},
                            {"steady", p.steady},
                            {"sim_time_s", p.sim_time_s},
                            {"particle_steps_per_s", p.particle_steps_per_s}};
  return write_atomically(dir, kProgressFile, j.dump() + "\n");
}

bool write_series(const std::string& dir, const std::vector<double>& t_s,
                  const std::vector<double>& aor_deg) {
  std::ostringstream csv;
  csv.precision(std::numeric_limits<double>::max_digits10);
  csv << "t_s,aor_deg\n";
  const std::size_t n = std::min(t_s.size(), aor_deg.size());
  for (std::size_t i = 0; i < n; ++i) csv << t_s[i] << ',' << aor_deg[i] << '\n';
  return write_atomically(dir, kSeriesFile, csv.str());
}

bool write_result(const std::string& dir, const nlohmann::json& result) {
  return write_atomically(dir, kResultFile, result.dump(2) + "\n");
}

std::optional<RunReport> read_progress(const std::string& dir) {
  const auto j = read_json(dir, kProgressFile);
  if (!j) return std::nullopt;
  RunReport r;
  r.progress.phase = j->value("phase", "");
  r.progress.fraction = j->value("fraction", 0.0);
  r.progress.eta_s = j->value("eta_s", 0.0);
  r.progress.current_aor_deg = j->value("current_aor_deg", 0.0);
  r.progress.steady = j->value("steady", false);
  r.particle_steps_per_s = j->value("particle_steps_per_s", 0.0);
  return r;
}

std::optional<storage::Series> read_series(const std::string& dir) {
  const auto text = read_text(dir, kSeriesFile);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  std::string line;
  if (!std::getline(in, line) || line != "t_s,aor_deg") return std::nullopt;
  storage::Series s;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) return std::nullopt;
    try {
      s.t_s.push_back(std::stod(line.substr(0, comma)));
      s.aor_deg.push_back(std::stod(line.substr(comma + 1)));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return s;
}

std::optional<nlohmann::json> read_result(const std::string& dir) {
  return read_json(dir, kResultFile);
}

}  // namespace repose::server::run_dir
