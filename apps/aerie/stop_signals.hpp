#pragma once
/// SIGINT and SIGTERM end a long command (`aerie sim`, `aerie vehicle`)
/// cleanly: the command polls `stop_signal()` and ends at its next step,
/// with every file written.

#include <csignal>

namespace aerie::cli {

/// Installs the handlers for its lifetime (and clears any earlier signal).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_[2]{};
};

/// The signal received since the handlers were installed (0: none).
[[nodiscard]] int stop_signal();
/// "SIGINT" or "SIGTERM", for the summary.
[[nodiscard]] const char* stop_signal_name();

}  // namespace aerie::cli
