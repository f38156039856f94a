#pragma once
// An `aerie` program started in the background (posix_spawn through the
// shell), its output in files: for the tests in which two programs talk to
// each other, and one of them may be killed.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "run_aerie.hpp"

extern char** environ;

namespace aerie::testing {

class AerieProcess {
 public:
  /// Starts `aerie ARGS`, its stdout and stderr into `dir`/NAME.out and .err.
  AerieProcess(const std::string& args, const std::filesystem::path& dir, const std::string& name)
      : out_(dir / (name + ".out")), err_(dir / (name + ".err")) {
    const std::string cmd = "exec " + std::string(AERIE_BINARY_DIR) + "/bin/aerie " + args + " >" +
                            out_.string() + " 2>" + err_.string();
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    if (posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
      pid_ = -1;
  }
  ~AerieProcess() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      (void)wait();
    }
  }
  AerieProcess(const AerieProcess&) = delete;
  AerieProcess& operator=(const AerieProcess&) = delete;

  [[nodiscard]] bool started() const { return pid_ > 0; }
  void kill(int signo) const {
    if (pid_ > 0 && !status_) ::kill(pid_, signo);
  }
  /// Waits for the end: the exit status, or 128 + N after signal N.
  int wait() {
    if (status_) return *status_;
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return *status_;
  }
  /// True once the process has ended (without waiting).
  bool ended() {
    if (status_) return true;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) != pid_) return false;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return true;
  }
  [[nodiscard]] std::string out() const { return slurp(out_); }
  [[nodiscard]] std::string err() const { return slurp(err_); }

 private:
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// Polls `done` every 50 ms for at most `timeout_s`; true if it came true.
inline bool wait_for(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

}  // namespace aerie::testing
