#pragma once
/// A campaign's directory (docs/campaigns.md):
///
///   DIR/plan.json          the runs and their arguments, rewritten at each start
///   DIR/runs/<id>/         the run's own `aerie sim --out` directory
///   DIR/runs/<id>.out|err  its standard output and error
///   DIR/runs/<id>.json     written (durably) when the run has ended: its
///                          arguments and exit status
///   DIR/flights.csv, DIR/campaign.json   the merged results
///
/// A run with a record whose arguments are the plan's is finished and kept:
/// a campaign killed or stopped resumes where it was, and no run is done
/// twice. A run stopped by a signal gets no record and is run again.

#include <filesystem>
#include <optional>
#include <string>

#include "aerie/campaign/plan.hpp"
#include "aerie/core/result.hpp"

namespace aerie::campaign {

struct RunRecord {
  int exit_code = 0;  ///< `aerie sim`'s exit status
  double wall_s = 0.0;
};

/// Exit statuses that end a run for good (docs/outputs.md): it did what was
/// asked (0), its input was bad (1), it went wrong (2), an internal error (3).
/// Anything else (a signal, 130, 143) leaves it to be run again.
[[nodiscard]] bool is_final_exit(int exit_code);

class CampaignDir {
 public:
  /// Creates `dir` when missing; refuses a directory with files that hold no
  /// campaign (no plan.json).
  [[nodiscard]] static Result<CampaignDir> open(const std::filesystem::path& dir);

  [[nodiscard]] Status write_plan(const Campaign& c, const Plan& plan) const;

  /// The run `id` as plan.json has it (for a task that runs one run).
  [[nodiscard]] Result<RunSpec> planned(const std::string& id) const;

  [[nodiscard]] std::filesystem::path run_dir(const RunSpec& r) const;
  /// Where the run's recording goes when it is recorded.
  [[nodiscard]] std::filesystem::path recording_path(const RunSpec& r) const;
  /// A run that ended with `exit_code`: its recording is removed when only
  /// failed runs keep theirs and it exited 0.
  void settle_recording(const RunSpec& r, int exit_code) const;
  [[nodiscard]] std::filesystem::path stdout_path(const RunSpec& r) const;
  [[nodiscard]] std::filesystem::path stderr_path(const RunSpec& r) const;
  /// The run's record, when it has one with the plan's arguments.
  [[nodiscard]] std::optional<RunRecord> finished(const RunSpec& r) const;
  /// True when the run has a record from other arguments (it is run again).
  [[nodiscard]] bool stale(const RunSpec& r) const;
  [[nodiscard]] Status record(const RunSpec& r, const RunRecord& rec) const;
  /// The last line the run wrote to its standard error ("" when none).
  [[nodiscard]] std::string last_error_line(const RunSpec& r) const;

  [[nodiscard]] const std::filesystem::path& path() const { return dir_; }

 private:
  explicit CampaignDir(std::filesystem::path dir) : dir_(std::move(dir)) {}
  [[nodiscard]] std::filesystem::path record_path(const RunSpec& r) const;
  std::filesystem::path dir_;
};

}  // namespace aerie::campaign
