#pragma once
/// `aerie station serve|status|mission upload|command|export`, and the
/// embedded station `aerie sim` starts when it is given none.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/station/server.hpp"

namespace aerie::cli {

void add_station_commands(CLI::App& app);

/// A station serving `data_dir` on an ephemeral loopback port, its campaign
/// started, checking uploaded missions against `vehicle`, its pad
/// `pad_size_m` across (throws CommandError).
[[nodiscard]] std::unique_ptr<station::Server> start_embedded_station(
    const std::filesystem::path& data_dir, const runtime::VehicleConfig& vehicle,
    double pad_size_m);

}  // namespace aerie::cli
