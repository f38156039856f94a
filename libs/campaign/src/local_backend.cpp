#include "aerie/campaign/local_backend.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <thread>

namespace aerie::campaign {
namespace {

using Clock = std::chrono::steady_clock;

// In the child, between fork and exec: only async-signal-safe calls.
[[noreturn]] void exec_child(const std::string& program, const std::vector<char*>& argv,
                             const char* out, const char* err, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the campaign died before the prctl
  const int o = ::open(out, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int e = ::open(err, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (o < 0 || e < 0 || ::dup2(o, STDOUT_FILENO) < 0 || ::dup2(e, STDERR_FILENO) < 0) ::_exit(126);
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) ::dup2(null, STDIN_FILENO);
  ::execv(program.c_str(), argv.data());
  ::_exit(127);
}

struct Running {
  size_t index;
  Clock::time_point start;
};

}  // namespace

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

Status LocalBackend::run(const std::vector<Job>& jobs,
                         const std::function<void(const JobEnd&)>& on_end,
                         const std::function<bool()>& stop) const {
  std::map<pid_t, Running> running;
  size_t next = 0;
  bool stopping = false;
  const pid_t self = ::getpid();
  while (next < jobs.size() || !running.empty()) {
    if (!stopping && stop()) {
      stopping = true;
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
    }
    while (!stopping && next < jobs.size() && static_cast<int>(running.size()) < jobs_) {
      const Job& job = jobs[next];
      std::vector<std::string> args{program_};
      args.insert(args.end(), job.argv.begin(), job.argv.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      const std::string out = job.stdout_path.string(), err = job.stderr_path.string();
      const pid_t pid = ::fork();
      if (pid < 0) {
        for (const auto& [p, r] : running) ::kill(p, SIGTERM);
        while (::wait(nullptr) > 0) {
        }
        return Error{std::string("cannot start a run: fork: ") + std::strerror(errno)};
      }
      if (pid == 0) exec_child(program_, argv, out.c_str(), err.c_str(), self);
      running[pid] = Running{next, Clock::now()};
      ++next;
    }
    if (stopping && running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    JobEnd end;
    end.index = it->second.index;
    end.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    end.wall_s = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    on_end(end);
  }
  return {};
}

}  // namespace aerie::campaign
