#pragma once
/// What a finished run left in its directory, read back: its flights.csv
/// (docs/outputs.md) and the totals of its summary.json that the campaign's
/// statistics need.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/result.hpp"

namespace aerie::campaign {

/// A CSV file (RFC 4180): a header row and rows of as many fields.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// The column named `name`, or -1.
  [[nodiscard]] int column(std::string_view name) const;
};

/// `name` names the text in messages.
[[nodiscard]] Result<CsvTable> parse_csv(std::string_view text, const std::string& name);

/// A CSV field that is a number, all of it; none for an empty field or text.
[[nodiscard]] std::optional<double> parse_number(std::string_view field);

/// A whole file of at most `max_bytes`; an error naming it otherwise.
[[nodiscard]] Result<std::string> read_text_file(const std::filesystem::path& file,
                                                 std::uintmax_t max_bytes);

struct RunSummary {
  double sim_s = 0.0;
  double data_flight_fraction = 0.0;
  int searches = 0;
  int aborted_approaches = 0;
  int crashes = 0;
};

struct RunResult {
  CsvTable flights;
  RunSummary summary;
};

/// The largest flights.csv or summary.json read (a run of a year of flights
/// writes a few MB).
inline constexpr std::uintmax_t kMaxRunFileBytes = std::uintmax_t{256} << 20;

[[nodiscard]] Result<RunResult> read_run(const std::filesystem::path& run_dir);

}  // namespace aerie::campaign
