#pragma once
/// QGroundControl plan files (".plan", the JSON format of QGroundControl's
/// developer guide, "Plan File Format"): import into a MissionSpec and export
/// from one. docs/mission-file.md, "QGroundControl plans", has the mapping
/// from each MAVLink command (common.xml, MAV_CMD) to what aerie flies.
///
/// The import converts item by item, or refuses the first item it cannot
/// honour with its index, its doJumpId, its command and what to change; it
/// never skips an item silently.

#include <string>

#include "aerie/core/result.hpp"
#include "aerie/guidance/geodetic.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/mission_file.hpp"

namespace aerie::guidance {

/// Largest plan file read [bytes]: a survey repeats its items, so plans are
/// bigger than YAML missions.
inline constexpr size_t kMaxPlanBytes = size_t{8} << 20;

/// The plan's mission, converted around `context.origin`, or, without one,
/// around the plan's own planned home (a note says which).
[[nodiscard]] Result<MissionSpec> import_plan_text(const std::string& text,
                                                   const std::string& source_name,
                                                   const MissionContext& context);
[[nodiscard]] Result<MissionSpec> import_plan_file(const std::string& path,
                                                   const MissionContext& context);

/// A plan QGroundControl opens, with `home` (the station origin) as its
/// planned home: a takeoff when the first waypoint is above home, a waypoint
/// per waypoint (hold time = hover), a speed change wherever the segment
/// speed changes, a return to launch at the end (a jump back to the first
/// waypoint, repeated forever, for a cyclic mission).
[[nodiscard]] std::string export_plan(const MissionSpec& mission, const GeoPoint& home);

}  // namespace aerie::guidance
