#pragma once
/// A campaign file (docs/campaigns.md): one base scenario flown over a range
/// of seeds in every cell of a sweep, each run an independent `aerie sim`.
///
///   name: wind-sweep
///   scenario: ../scenarios/landings-30kmh.yaml
///   seeds: 1:20
///   flights: 5
///   duration: 12h
///   set: {camera.illumination: 0.8}
///   sweep:
///     wind.mean_kmh: [0, 15, 30, 45]
///     bundle: [../bundles/flight.yaml, ../bundles/improved.yaml]
///
/// The sweep's keys are crossed (every combination is a cell). Scenario keys
/// that name a file (sim::kScenarioFileKeys) are resolved against the
/// campaign file's folder, as the scenario's own paths are against its folder.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/result.hpp"

namespace aerie::campaign {

/// The most cells and runs a campaign may hold: far beyond any study, and a
/// bound on what a typing error can make it allocate (a plan keeps about a
/// kilobyte of arguments per run).
inline constexpr size_t kMaxCells = 10'000;
inline constexpr size_t kMaxRuns = 100'000;

struct SeedRange {
  uint64_t first = 1;
  uint64_t last = 1;
  [[nodiscard]] uint64_t count() const { return last - first + 1; }
  bool operator==(const SeedRange&) const = default;
};

/// "A:B" with A <= B, both non-negative integers.
[[nodiscard]] Result<SeedRange> parse_seed_range(std::string_view text);

/// A scenario key and its value: `value` as written (the flight table's
/// column), `argument` as passed to `aerie sim --set` (a file key's path
/// resolved).
struct Setting {
  std::string key;
  std::string value;
  std::string argument;
  bool operator==(const Setting&) const = default;
};

struct SweepAxis {
  std::string key;
  std::vector<Setting> values;  ///< each with `key`
};

/// Which runs keep a recording (`aerie sim --record`, docs/recording.md) in
/// their directory as run.mcap: none, every run, or only those whose
/// `aerie sim` did not exit 0.
enum class RecordRuns { kNone, kAll, kFailed };
[[nodiscard]] const char* to_string(RecordRuns r);
/// "none", "all" or "failed"; nullopt for anything else.
[[nodiscard]] std::optional<RecordRuns> parse_record_runs(std::string_view text);

struct Campaign {
  std::string path;           ///< the campaign file, as given
  std::string name;           ///< `name`, else the file's stem
  std::string scenario_path;  ///< resolved against the campaign file's folder
  SeedRange seeds;
  int flights = 0;                      ///< per run; 0: the duration alone stops it
  std::optional<std::string> duration;  ///< per run, as `aerie sim --duration` takes it
  std::vector<Setting> set;             ///< fixed overrides of every run
  std::vector<SweepAxis> sweep;
  RecordRuns record = RecordRuns::kNone;
  /// Cells in the sweep: the product of the axes' lengths (1 without a sweep).
  [[nodiscard]] size_t cell_count() const;
};

[[nodiscard]] Result<Campaign> load_campaign(const std::string& path);

/// The command line over the file, so that a small version of any campaign
/// runs without editing it.
struct CampaignOverrides {
  std::optional<std::string> seeds;  ///< "A:B"
  std::optional<int> flights;
  std::optional<std::string> duration;
  std::vector<std::string> set;       ///< KEY=VALUE; a swept key is then fixed at VALUE
  std::optional<std::string> record;  ///< none, all or failed
};

[[nodiscard]] Result<Campaign> apply_overrides(Campaign c, const CampaignOverrides& o);

}  // namespace aerie::campaign
