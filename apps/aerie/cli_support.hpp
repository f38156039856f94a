#pragma once
/// Small helpers shared by the subcommands of `aerie`.

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace aerie::cli {

/// Thrown by a command for a user-facing failure; main prints it and exits 1.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a command whose run went wrong although its input was good (a
/// crash, a flight that did not land, an estimate that went NaN), after its
/// report is printed; main prints the reason and exits 2 (docs/outputs.md).
class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a command that has printed what it had to and ends with a
/// particular exit status (128 + N after signal N, by the shell's convention).
class ExitRequest : public std::exception {
 public:
  explicit ExitRequest(int status) : status_(status) {}
  [[nodiscard]] int status() const { return status_; }
  [[nodiscard]] const char* what() const noexcept override { return "exit"; }

 private:
  int status_;
};

/// A CLI11 check that a number is finite and within [lo, hi] (CLI::Range
/// lets NaN through: every comparison with it is false).
[[nodiscard]] CLI::Validator finite_in(double lo, double hi);

/// The directory default configuration files come from.
[[nodiscard]] std::string config_dir();
/// A file under the configuration directory, e.g. "vehicles/pelican.yaml".
[[nodiscard]] std::string config_path(const std::string& relative);

/// Writes `contents` to `path` through a temporary file and a rename, so a
/// failure never leaves a truncated file (and never clobbers an existing one).
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace aerie::cli
