#pragma once
/// The checkpoint of an `aerie sim` run (`--out DIR`): DIR/checkpoint.sqlite,
/// a snapshot of the engine's storage holding a JSON note with the run's
/// state at that moment and what the run was started from, so that
/// `--resume` can continue it (docs/reliability.md, "Resuming a run").

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aerie/runtime/autonomy_run.hpp"

namespace aerie::cli {

/// How far each of the run's CSV files had been written [bytes].
struct CsvSizes {
  uint64_t events = 0, flights = 0, resources = 0, battery = 0;
};

/// A checkpoint and the run it belongs to.
struct ResumePoint {
  runtime::RunCheckpoint checkpoint;
  std::string scenario_path;           ///< as the run was started
  std::vector<std::string> overrides;  ///< the run's --set and --seed, in order
  double duration_s = 0.0;             ///< the run's stopping rule (a resume may extend it)
  int max_flights = 0;
  CsvSizes sizes;
};

/// The note stored in a checkpoint snapshot.
[[nodiscard]] std::string checkpoint_note(const ResumePoint& p);
/// Reads the checkpoint at `path`; throws CommandError naming the file and
/// the key when it is missing or not what `checkpoint_note` writes.
[[nodiscard]] ResumePoint read_checkpoint(const std::filesystem::path& path);

}  // namespace aerie::cli
