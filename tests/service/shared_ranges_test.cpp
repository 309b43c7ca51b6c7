// Issue 33, item 3: the two adapters of service/ (the HTTP API and the command line) refuse the
// same out-of-range value of every input they share, each naming the one range of
// quantities/input_ranges.hpp. The real `repose` binary: its subcommands, and `repose serve`
// over HTTP.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "quantities/input_ranges.hpp"
#include "tests/server/http_client.hpp"
#include "tests/server/server_process.hpp"

namespace repose {
namespace {

struct Shared {
  const quantities::InputRange* range;
  std::string cli;     // arguments of `repose` giving the bad value
  std::string method;  // the HTTP request giving the same value
  std::string target;
  std::string body;
};

// The value every case gives lies outside its quantity's range.
std::vector<Shared> shared_inputs() {
  using namespace quantities;
  const std::string one = R"("measurements":[{"rpm":10,"aor_deg":38,"aor_sd_deg":0.5}])";
  const std::string design = R"("preset":"tiny","design":"sobol","n":2)";
  return {
      {&kPriorMuS, "calibrate m.csv --prior-mu-s 1.5", "POST", "/v1/calibrate",
       "{" + one + R"(,"prior_mu_s":1.5})"},
      {&kAorDeg, "calibrate --target-aor-deg 95 --mu-s 0.5 --mu-r 0.3", "GET",
       "/v1/predict/rpm?mu_s=0.5&mu_r=0.3&aor_deg=95", ""},
      {&kMuS, "calibrate --target-aor-deg 30 --mu-s 11 --mu-r 0.3", "GET",
       "/v1/predict/rpm?mu_s=11&mu_r=0.3&aor_deg=30", ""},
      {&kRpm, "design --kind sobol --rpm-min 0.05", "POST", "/v1/sweeps",
       "{" + design + R"(,"box":{"rpm_lo":0.05}})"},
      {&kRpm, "design --kind sobol --rpm-max 250", "POST", "/v1/sweeps",
       "{" + design + R"(,"box":{"rpm_hi":250}})"},
      {&kMuS, "design --kind sobol --mu-s-max 11", "POST", "/v1/sweeps",
       "{" + design + R"(,"box":{"mu_s_hi":11}})"},
      {&kMuR, "design --kind sobol --mu-r-min=-1", "POST", "/v1/sweeps",
       "{" + design + R"(,"box":{"mu_r_lo":-1}})"},
      {&kDrumDiameterM, "design --kind sobol --diameter-m 20", "POST", "/v1/sweeps",
       "{" + design + R"(,"base":{"drum_diameter_m":20}})"},
      {&kAlpha, "diagnose m.csv --alpha 0.9", "GET", "/v1/diagnosis?results=tiny&alpha=0.9", ""},
      {&kMuS, "diagnose m.csv --mu-s 11", "GET", "/v1/predict?mu_s=11&mu_r=0.3&rpm=20", ""},
      {&kDrumDiameterM, "diagnose m.csv --drum-diameter-m 0.001", "GET",
       "/v1/predict?mu_s=0.5&mu_r=0.3&rpm=20&drum_diameter_m=0.001", ""},
  };
}

struct Ran {
  int code = -1;
  std::string output;  // stdout and stderr
};

Ran run_cli(const std::string& args) {
  Ran r;
  const std::string command = testing::repose_binary() + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0;)
    r.output.append(buffer, n);
  const int status = ::pclose(pipe.release());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(SharedRanges, TheCliAndTheHttpApiRefuseTheSameOutOfRangeValueNamingTheSameRange) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("repose_shared_ranges_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  testing::ServerProcess server(dir, {"--workers", "1", "--threads-per-job", "1"});
  server.start();
  for (const Shared& s : shared_inputs()) {
    const std::string allowed = "is outside the allowed range " + s.range->text();
    const Ran cli = run_cli(s.cli);
    EXPECT_NE(cli.code, 0) << s.cli;
    EXPECT_NE(cli.output.find(allowed), std::string::npos) << s.cli << ": " << cli.output;
    const auto reply = testing::http(server.port(), s.method, s.target, s.body,
                                     {{"Content-Type", "application/json"}});
    EXPECT_EQ(reply.status, 422) << s.target << " " << s.body;
    EXPECT_NE(reply.body.find(allowed), std::string::npos) << s.target << ": " << reply.body;
  }
  EXPECT_EQ(server.stop(), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace repose
