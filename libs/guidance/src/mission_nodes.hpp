#pragma once
// Internal to the mission planner: how each waypoint of a mission is passed
// (docs/mission-file.md, "Corner speeds"). A waypoint is either a stop, a
// corner cut by a velocity blend, or passed straight on. Each node may use at
// most half of each segment it touches, so that nodes never compete for the
// same stretch of a segment and each is planned on its own.
//
// Where a corner cannot be cut at the segments' speeds (the blend would need
// more than half a segment, or would pass farther than corner_tolerance_m
// from the waypoint), the corner is taken at a lower speed: the vehicle slows
// along the incoming straight line, cuts the corner at that speed and speeds
// up again along the outgoing line. Where no lower speed works the corner
// becomes a stop; where a segment is too short to start or stop on at its
// speed, the whole segment is flown slower.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/mission.hpp"

namespace aerie::guidance::detail {

struct Leg {
  Eigen::Vector3d from, to, u;  // u: unit direction
  double length = 0.0;
  double commanded_mps = 0.0;  // the speed the mission asks for
  double speed = 0.0;          // the speed flown (lowered on a short segment)
  [[nodiscard]] Eigen::Vector3d velocity() const { return speed * u; }
};

enum class NodeKind { kStop, kCorner, kStraight };

struct NodePlan {
  NodeKind kind = NodeKind::kStraight;
  double t_in = 0.0;        // stop: blend from the incoming speed to rest [s]
  double t_out = 0.0;       // stop: blend from rest to the outgoing speed [s]
  double t_corner = 0.0;    // corner: the blend that cuts it [s]
  double scale = 1.0;       // corner: its speed over the segments' speeds
  double t_slow = 0.0;      // corner: blend down to the corner's speed [s]
  double t_speed_up = 0.0;  // corner: blend back up to the outgoing speed [s]
  double d_in = 0.0;        // length used on the incoming segment [m]
  double d_out = 0.0;       // length used on the outgoing segment [m]
};

struct NodeSet {
  std::vector<Leg> legs;        // leg k joins node k and node k+1
  std::vector<NodePlan> nodes;  // node k joins leg k-1 and leg k
  std::vector<SlowedWaypoint> slowed;
};

// "FILE:LINE: waypoints[k]", or "waypoints[k]" for a mission built in code.
[[nodiscard]] std::string waypoint_key(const MissionSpec& spec, int k);
// A number with 3 significant digits, for messages.
[[nodiscard]] std::string format_number(double v);

// Plans every node of a validated mission. Fails only when a segment speed
// exceeds the vehicle's limit or no speed at all lets a segment be flown.
[[nodiscard]] Result<NodeSet> plan_nodes(const MissionSpec& spec, const VehicleLimits& limits,
                                         const PlannerParams& planner);

}  // namespace aerie::guidance::detail
