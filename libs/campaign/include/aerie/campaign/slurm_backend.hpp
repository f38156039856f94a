#pragma once
/// The Slurm back end: a campaign's runs as Slurm job arrays (`sbatch
/// --array`), one array task per run. Slurm is the scheduler; this only
/// submits, watches the queue and submits again what failed.
///
/// Each task runs `aerie campaign-task --out DIR --list FILE --index
/// $SLURM_ARRAY_TASK_ID`, which flies the run named on that line of FILE
/// and writes its record (campaign_dir.hpp) itself. The campaign directory
/// must therefore be on a file system the nodes share, and the `aerie`
/// program at the same path on every node (docs/campaigns.md).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "aerie/campaign/campaign_dir.hpp"
#include "aerie/core/result.hpp"

namespace aerie::campaign {

struct SlurmOptions {
  std::string job_name = "aerie";  ///< sbatch --job-name (the campaign's name)
  std::string partition;           ///< sbatch --partition ("": the cluster's default)
  std::string time;                ///< sbatch --time per task ("": the partition's default)
  /// How many times the runs of failed tasks are submitted again.
  int resubmits = 2;
  /// How often the queue and the records are looked at.
  double poll_s = 2.0;
  /// Most tasks in one array (Slurm's MaxArraySize is 1001 unless raised).
  size_t max_array_tasks = 1000;
};

class SlurmBackend {
 public:
  /// `program`: the `aerie` executable the tasks run (its path on the nodes).
  SlurmBackend(std::string program, SlurmOptions o) : program_(std::move(program)), o_(o) {}

  /// Submits the runs `pending` (indices into `plan.runs`) and waits until
  /// each has a record or has failed `resubmits + 1` times. `on_record` is
  /// called for each record as it appears; `note` with a line for the user
  /// (a submission, a resubmission). Polls `stop`: once true, the arrays are
  /// cancelled (scancel) and it returns. Fails when sbatch or squeue does,
  /// with their own words.
  [[nodiscard]] Status run(const CampaignDir& dir, const Plan& plan,
                           const std::vector<size_t>& pending,
                           const std::function<void(size_t, const RunRecord&)>& on_record,
                           const std::function<void(const std::string&)>& note,
                           const std::function<bool()>& stop) const;

 private:
  [[nodiscard]] Result<std::string> submit(const CampaignDir& dir, const Plan& plan,
                                           const std::vector<size_t>& runs, int batch) const;
  std::string program_;
  SlurmOptions o_;
};

/// Runs `argv` (found on PATH), its standard output captured; an error
/// holding its standard error when it exits non-zero.
[[nodiscard]] Result<std::string> run_tool(const std::vector<std::string>& argv);

}  // namespace aerie::campaign
