#pragma once
/// `aerie campaign`: many `aerie sim` runs over seeds and a sweep, merged
/// into one flight table and per-cell statistics (docs/campaigns.md).

#include <CLI/CLI.hpp>

namespace aerie::cli {

void add_campaign_command(CLI::App& app);

}  // namespace aerie::cli
