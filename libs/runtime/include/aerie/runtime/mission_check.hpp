#pragma once
/// The checks every mission passes before it is flown, wherever it comes
/// from: `aerie mission check`, the landing station's mission upload, and
/// the vehicle adopting an uploaded mission. The mission is planned within
/// the vehicle's limits and the planned trajectory measured against them.

#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/transfer.hpp"
#include "aerie/runtime/vehicle_config.hpp"

namespace aerie::runtime {

struct CheckedMission {
  guidance::MissionSpec spec;
  guidance::Trajectory trajectory;
  guidance::TrajectoryStats stats;
  /// The waypoints flown slower than the mission asks, in waypoint order.
  std::vector<guidance::SlowedWaypoint> slowed;
};

/// Plans `spec` for `vehicle`; the error is one sentence naming the file
/// (`spec.source`) and line, or the limit broken.
[[nodiscard]] Result<CheckedMission> check_mission(const guidance::MissionSpec& spec,
                                                   const VehicleConfig& vehicle);
/// The formats a mission's text may come in: aerie's YAML, or a
/// QGroundControl plan (guidance/qgc_plan.hpp).
enum class MissionFormat { kYaml, kPlan };
/// "yaml" or "plan" (the landing station's names for them); none otherwise.
[[nodiscard]] std::optional<MissionFormat> mission_format(const std::string& name);

/// The same for the text of a mission file named `source_name`, read against
/// `context` (the station origin; the vehicle's speed limit is filled in).
[[nodiscard]] Result<CheckedMission> check_mission_text(const std::string& text,
                                                        const std::string& source_name,
                                                        const VehicleConfig& vehicle,
                                                        MissionFormat format = MissionFormat::kYaml,
                                                        guidance::MissionContext context = {});

}  // namespace aerie::runtime
