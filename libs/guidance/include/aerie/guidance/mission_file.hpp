#pragma once
/// The mission YAML (documented in docs/mission-file.md):
///
///   name: field-survey
///   cruise_speed_mps: 2.0
///   repeat: once            # once | cyclic
///   corner_tolerance_m: 1.0 # optional
///   yaw_deg: 0              # optional, heading held during the mission
///   waypoints:              # local ENU metres relative to home
///     - {p: [0, 0, 10], hover_s: 5}
///     - {p: [20, 0, 10], speed_mps: 1.5}   # speed of the segment leaving it
///     - {geo: [34.2015, -118.1712, 10]}     # or: latitude, longitude [deg],
///                                           # altitude above home [m]

#include <optional>
#include <string>

#include "aerie/core/params.hpp"
#include "aerie/guidance/geodetic.hpp"
#include "aerie/guidance/mission.hpp"

namespace aerie::guidance {

// The limits of a mission file, whatever its format (docs/mission-file.md):
// what a rotorcraft mission can be, so that no accepted file makes the
// planner loop or allocate without bound. The vehicle's own limits (speed,
// endurance) are checked against the plan afterwards.
inline constexpr double kMinSpeedMps = 0.1, kMaxSpeedMps = 100.0;
inline constexpr double kMaxHoverS = 3600.0;    // an hour: beyond any battery here
inline constexpr double kMaxExtentM = 10000.0;  // waypoints within 10 km of home
inline constexpr size_t kMaxWaypoints = 10000;
inline constexpr double kMaxLapS = 4.0 * 3600.0;  // one pass (a lap if cyclic): 4 h at most

/// One pass of the mission at its speeds, hovers included (a lower bound of
/// the planned duration: the plan adds the accelerations) [s].
[[nodiscard]] double nominal_lap_s(const MissionSpec& spec);
/// Why one pass is longer than kMaxLapS, if it is.
[[nodiscard]] std::optional<std::string> lap_too_long(const MissionSpec& spec);

/// What a mission file is read against.
struct MissionContext {
  /// The station origin (a scenario's `origin`, or a vehicle's saved home):
  /// where `geo` waypoints are converted around. Without it a file with
  /// `geo` waypoints is refused, naming the waypoint.
  std::optional<GeoPoint> origin;
  /// The vehicle's speed limit [m/s]: a QGroundControl plan's hoverSpeed is
  /// capped to it (and the import says so).
  double max_speed_mps = kMaxSpeedMps;
};

/// Reads and structurally validates a mission map; throws params::ConfigError
/// naming the file, line and key.
[[nodiscard]] MissionSpec read_mission(const params::Reader& r, const MissionContext& context = {});

/// Loads a mission file: aerie's YAML, or a QGroundControl plan when its
/// name ends in ".plan" (qgc_plan.hpp).
[[nodiscard]] Result<MissionSpec> load_mission_file(const std::string& path,
                                                    const MissionContext& context = {});
/// A mission as aerie's YAML mission file (positions as `p`, to 0.1 mm),
/// which load_mission_text reads back to the same mission; `header` is
/// written first as comment lines.
[[nodiscard]] std::string to_yaml(const MissionSpec& mission, const std::string& header = "");

/// The same from the text of a mission file (an upload to the landing
/// station); `source_name` stands in for the file's name in messages.
[[nodiscard]] Result<MissionSpec> load_mission_text(const std::string& text,
                                                    const std::string& source_name,
                                                    const MissionContext& context = {});

}  // namespace aerie::guidance
