#pragma once
/// `aerie log export FILE.mcap --csv DIR`: a recording's channels as CSV
/// files (docs/recording.md, "CSV export").

#include <CLI/CLI.hpp>

namespace aerie::cli {

void add_log_command(CLI::App& app);

}  // namespace aerie::cli
