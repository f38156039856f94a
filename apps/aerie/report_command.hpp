#pragma once
/// `aerie report DIR`: the self-contained HTML page of a run, a campaign or
/// a bundle study (docs/campaigns.md, "The report").

#include <CLI/CLI.hpp>
#include <string>

namespace aerie::cli {

void add_report_command(CLI::App& app);
/// Writes DIR/report.html and returns its path (throws CommandError).
std::string write_report(const std::string& dir);

}  // namespace aerie::cli
