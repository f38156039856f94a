#pragma once

#include <CLI/CLI.hpp>

namespace aerie::cli {

/// `aerie mission check|plan`.
void add_mission_commands(CLI::App& app);

}  // namespace aerie::cli
