#pragma once

#include <CLI/CLI.hpp>

namespace aerie::cli {

/// `aerie pad render`, `aerie camera render`, `aerie detect`,
/// `aerie bundle calibrate`, `aerie bundle study`.
void add_vision_commands(CLI::App& app);

}  // namespace aerie::cli
