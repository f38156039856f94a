#pragma once

#include <CLI/CLI.hpp>

namespace aerie::cli {

/// `aerie sim [SCENARIO] [--duration D] [--seed N] [--set KEY=VALUE]... [--out DIR] [--json]`:
/// the whole autonomous system in SITL.
void add_sim_command(CLI::App& app);

}  // namespace aerie::cli
