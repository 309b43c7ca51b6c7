// Starts the real `repose serve` binary on 127.0.0.1 with a free port (--port 0, read back from
// its log) and a SQLite file in a temporary folder; stops it with a signal. For slow tests.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace repose::testing {

// The `repose` binary of the same build (build/PRESET/server/repose beside this test's
// build/PRESET/tests/), found from the test's own path so that its object does not depend on
// where the tree was cloned.
inline std::string repose_binary() {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  return (self.parent_path().parent_path() / "server" / "repose").string();
}

class ServerProcess {
 public:
  // `dir` holds the database (repose.db) and the log; it survives restarts.
  ServerProcess(std::filesystem::path dir, std::vector<std::string> extra_args = {},
                std::string host = "127.0.0.1")
      : dir_(std::move(dir)), extra_(std::move(extra_args)), host_(std::move(host)) {}
  ~ServerProcess() { kill_hard(); }

  void start() {
    // A fresh log name per start, so the port of an earlier run is never read back.
    static int starts = 0;
    log_ = dir_ / ("server-" + std::to_string(++starts) + ".log");
    std::filesystem::remove(log_);
    std::vector<std::string> args = {
        repose_binary(), "serve", "--db",   (dir_ / "repose.db").string(),
        "--host",        host_,   "--port", "0"};
    args.insert(args.end(), extra_.begin(), extra_.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+))");
    while (std::chrono::steady_clock::now() < deadline) {
      std::smatch m;
      const std::string text = log();
      if (std::regex_search(text, m, listening)) {
        port_ = static_cast<std::uint16_t>(std::stoi(m[1]));
        return;
      }
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("repose serve exited at start:\n" + text);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    throw std::runtime_error("repose serve did not start:\n" + log());
  }

  // Sends the signal and waits for the exit; returns the exit code (or 128 + signal).
  int stop(int signal = SIGTERM, std::chrono::seconds timeout = std::chrono::seconds(20)) {
    if (pid_ <= 0) return -1;
    ::kill(pid_, signal);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill_hard();
    return -2;
  }

  void kill_hard() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

  std::uint16_t port() const { return port_; }
  std::string log() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> extra_;
  std::string host_;
  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace repose::testing
