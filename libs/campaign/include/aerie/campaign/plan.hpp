#pragma once
/// A campaign's runs: every seed in every cell, each an `aerie sim` with its
/// own arguments and directory. The order is fixed by the campaign alone
/// (seed after seed, the cells of a seed together), so that the merged table
/// and the statistics do not depend on how many runs go at once, or where.

#include <cstdint>
#include <string>
#include <vector>

#include "aerie/campaign/campaign_file.hpp"
#include "aerie/core/result.hpp"

namespace aerie::campaign {

/// One combination of the sweep's values (one per axis, in the file's order).
struct Cell {
  size_t index = 0;
  std::vector<Setting> values;
};

struct RunSpec {
  std::string id;  ///< "c<cell>-s<seed>": its directory under DIR/runs/
  size_t cell = 0;
  uint64_t seed = 0;
  /// The arguments of `aerie` that run it, without `--out`.
  std::vector<std::string> sim_args;
  /// Whether it is recorded (its run.mcap; not among the arguments, which
  /// decide whether a finished run is kept on a resume, and a recording
  /// does not change a run's results).
  RecordRuns record = RecordRuns::kNone;
};

struct Plan {
  std::vector<Cell> cells;
  std::vector<RunSpec> runs;
};

[[nodiscard]] Plan make_plan(const Campaign& c);

/// Loads the scenario of every cell with its overrides, so that a bad sweep
/// value is one sentence before any run starts: "FILE: sweep cell
/// wind.mean_kmh=999: <the scenario's own message>".
[[nodiscard]] Status check_cells(const Campaign& c, const Plan& plan);

}  // namespace aerie::campaign
