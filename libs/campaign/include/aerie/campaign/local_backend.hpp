#pragma once
/// The local back end: a campaign's runs as child processes of this
/// machine, at most `jobs` at once. Each child is the `aerie` program itself
/// (an independent `aerie sim`); it dies with the campaign (PR_SET_PDEATHSIG),
/// so that a killed campaign leaves no run writing behind it.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"

namespace aerie::campaign {

struct Job {
  std::vector<std::string> argv;  ///< without the program
  std::filesystem::path stdout_path;
  std::filesystem::path stderr_path;
};

struct JobEnd {
  size_t index = 0;   ///< into the jobs given
  int exit_code = 0;  ///< the exit status; 128 + N for a child killed by signal N
  double wall_s = 0.0;
};

class LocalBackend {
 public:
  /// `program`: the executable each job runs (its argv[0]).
  LocalBackend(std::string program, int jobs) : program_(std::move(program)), jobs_(jobs) {}

  /// Runs every job; `on_end` as each ends, in the order they end. Polls
  /// `stop` between ends: once true, no job more is started, the running
  /// ones are sent SIGTERM (they write their files and exit) and waited for.
  /// Fails only when a process cannot be started.
  [[nodiscard]] Status run(const std::vector<Job>& jobs,
                           const std::function<void(const JobEnd&)>& on_end,
                           const std::function<bool()>& stop) const;

 private:
  std::string program_;
  int jobs_;
};

/// The cores this process may run on (its CPU affinity), at least 1.
[[nodiscard]] int available_cores();

}  // namespace aerie::campaign
