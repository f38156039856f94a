#pragma once
/// Mission trajectories (paper §5, "segment 2"): straight constant-velocity
/// segments between user waypoints, velocity changes filleted by transfer
/// pieces (velocity blends), optional hover at any waypoint.
///
/// Geometry of the result:
///  - Between fillets the vehicle flies exactly on the line between two
///    consecutive waypoints at the segment's speed (straight, as remote sensing
///    needs).
///  - The first and last waypoint, and every waypoint with `hover_s > 0`, are
///    stops: the vehicle decelerates along the incoming line, stops exactly on
///    the waypoint, hovers, and accelerates along the outgoing line.
///  - At any other waypoint a blend cuts the corner; its closest approach to
///    the waypoint stays within `corner_tolerance_m`. Where that blend does
///    not fit at the segments' speeds, the vehicle slows down along the
///    incoming line to the highest speed at which it fits, cuts the corner
///    there and speeds up again along the outgoing line; if no speed fits, it
///    stops on the waypoint. A segment too short to start or stop on at its
///    speed is flown at the highest speed that fits.
///  - A cyclic mission flies waypoint 0 -> ... -> last -> 0, starting and ending
///    each lap at rest on waypoint 0 (hovering there first if asked), so that a
///    lap can be rewound seamlessly by the sequencer.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/guidance/geofence.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/trajectory.hpp"

namespace aerie::guidance {

struct Waypoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< local ENU relative to home [m]
  double hover_s = 0.0;                           ///< time at rest here [s]
  /// Speed of the segment that leaves this waypoint [m/s]; cruise speed if unset.
  std::optional<double> speed_mps;
  int line = 0;  ///< its line in the mission file; 0 when not read from one
};

enum class Repeat { kOnce, kCyclic };

struct MissionSpec {
  std::string name;
  double cruise_speed_mps = 2.0;
  Repeat repeat = Repeat::kOnce;
  std::vector<Waypoint> waypoints;
  double corner_tolerance_m = 1.0;  ///< max closest-approach distance at a corner [m]
  double yaw_rad = 0.0;             ///< heading held during the mission [rad]
  /// The file it was read from, named with the waypoint's line in planning
  /// errors; empty for a mission built in code.
  std::string source;
  /// What converting it from another format decided that its user should
  /// know (a QGroundControl plan's capped speed, a takeoff position not
  /// used, ...); `aerie mission check` and `mission import` print them.
  std::vector<std::string> notes;
  /// Where the vehicle may fly (empty: anywhere): `aerie mission check`
  /// refuses a plan that leaves it, and in flight a breach ends the mission.
  Geofence geofence;
};

/// Lowest altitude a waypoint may have [m].
inline constexpr double kMinWaypointAltitude = 0.5;

/// A structural problem with a mission: the waypoint (-1 for the mission
/// itself), the key concerned and what is wrong.
struct MissionProblem {
  int waypoint = -1;
  std::string key;
  std::string message;
};
/// The first structural problem (fewer than 2 waypoints, a waypoint repeating
/// the previous one, a non-positive speed, a waypoint below 0.5 m, ...), if any.
[[nodiscard]] std::optional<MissionProblem> find_problem(const MissionSpec& spec);

/// Why the planner flies a waypoint slower than the mission asks
/// (docs/mission-file.md, "Corner speeds").
enum class SlowReason {
  kCorner,        ///< the corner is cut at a lower speed
  kStop,          ///< no lower speed cuts the corner: the vehicle stops on the waypoint
  kShortSegment,  ///< the segment leaving it is too short to start or stop on at its speed
};

struct SlowedWaypoint {
  int waypoint = 0;
  double from_mps = 0.0;  ///< the speed the mission asks for there
  double to_mps = 0.0;    ///< the speed flown there (0: a stop)
  SlowReason reason = SlowReason::kCorner;
};

/// "corner", "stop" or "short segment".
[[nodiscard]] const char* to_string(SlowReason reason);

/// Plans the mission (once: one pass; cyclic: one lap). Where a corner, a
/// start or a stop does not fit at the commanded speed, the speed is lowered
/// there (the header comment of this file says how) and, if `slowed` is given,
/// each such waypoint is listed in it. Fails with a message naming the
/// waypoint when the spec is invalid or a segment is faster than the vehicle.
[[nodiscard]] Result<Trajectory> build_mission_trajectory(
    const MissionSpec& spec, const VehicleLimits& limits, const PlannerParams& planner,
    std::vector<SlowedWaypoint>* slowed = nullptr);

/// Rest-to-rest flight along the straight line from `from` to `to` at
/// `speed_mps` (starts and stops on the line, as a mission leg). No altitude
/// rule applies (takeoffs and landings start and end on the ground).
[[nodiscard]] Result<Trajectory> build_straight_line(const Eigen::Vector3d& from,
                                                     const Eigen::Vector3d& to, double speed_mps,
                                                     double yaw, const VehicleLimits& limits,
                                                     const PlannerParams& planner);

}  // namespace aerie::guidance
