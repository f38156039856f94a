#pragma once

#include <CLI/CLI.hpp>

namespace aerie::cli {

/// `aerie estimate replay --format inertialnav DIR [--json]`.
void add_estimate_commands(CLI::App& app);

}  // namespace aerie::cli
