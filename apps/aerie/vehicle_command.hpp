#pragma once

#include <CLI/CLI.hpp>

namespace aerie::cli {

/// `aerie vehicle SITE --mavlink ADDRESS [--vehicle V] [--camera SOURCE]
/// [--duration D] [--flights N] [--set KEY=VALUE]... [--out DIR] [--json]`:
/// the onboard software on a companion computer beside a MAVLink autopilot
/// (docs/companion.md).
void add_vehicle_command(CLI::App& app);

}  // namespace aerie::cli
