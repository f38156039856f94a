#pragma once

#include <CLI/CLI.hpp>

namespace aerie::cli {

/// `aerie fly MISSION [--scenario S] [--set KEY=VALUE]... [--json]`.
void add_fly_command(CLI::App& app);

}  // namespace aerie::cli
