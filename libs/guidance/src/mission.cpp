#include "aerie/guidance/mission.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mission_nodes.hpp"

namespace aerie::guidance {

namespace detail {

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

std::string waypoint_key(const MissionSpec& spec, int k) {
  const int line = spec.waypoints[static_cast<size_t>(k)].line;
  const std::string at =
      spec.source.empty() || line <= 0 ? "" : spec.source + ":" + std::to_string(line) + ": ";
  return at + "waypoints[" + std::to_string(k) + "]";
}

}  // namespace detail

const char* to_string(SlowReason reason) {
  switch (reason) {
    case SlowReason::kCorner:
      return "corner";
    case SlowReason::kStop:
      return "stop";
    case SlowReason::kShortSegment:
      return "short segment";
  }
  return "?";
}

namespace {

using detail::format_number;
using detail::Leg;
using detail::NodeKind;
using detail::NodePlan;
using Eigen::Vector3d;

constexpr double kSameWaypointM = 1e-3;

std::array<Polynomial9, 4> piece(const Vector3d& p0, const Vector3d& v0, const Vector3d& p1,
                                 const Vector3d& v1, double T, double yaw) {
  std::array<Polynomial9, 4> ch;
  for (int i = 0; i < 3; ++i) {
    ch[i] = Polynomial9::fully_constrained({p0[i], v0[i], 0, 0, 0}, {p1[i], v1[i], 0, 0, 0}, T);
  }
  ch[3] = Polynomial9::linear(yaw, 0.0, T);
  return ch;
}

std::array<Polynomial9, 4> line(const Vector3d& p0, const Vector3d& v, double T, double yaw) {
  std::array<Polynomial9, 4> ch;
  for (int i = 0; i < 3; ++i) ch[i] = Polynomial9::linear(p0[i], v[i], T);
  ch[3] = Polynomial9::linear(yaw, 0.0, T);
  return ch;
}

}  // namespace

std::optional<MissionProblem> find_problem(const MissionSpec& spec) {
  const auto& w = spec.waypoints;
  const int n = static_cast<int>(w.size());
  if (n < 2) {
    return MissionProblem{-1, "waypoints",
                          "a mission needs at least 2 waypoints, got " + std::to_string(n)};
  }
  if (!(spec.cruise_speed_mps > 0.0)) {
    return MissionProblem{-1, "cruise_speed_mps", "speed must be > 0"};
  }
  if (!(spec.corner_tolerance_m > 0.0)) {
    return MissionProblem{-1, "corner_tolerance_m", "tolerance must be > 0"};
  }
  for (int i = 0; i < n; ++i) {
    if (w[i].p_W.z() < kMinWaypointAltitude) {
      return MissionProblem{
          i, "p",
          "waypoint altitude " + format_number(w[i].p_W.z()) + " m is below the minimum of 0.5 m"};
    }
    if (w[i].speed_mps && !(*w[i].speed_mps > 0.0)) {
      return MissionProblem{i, "speed_mps", "speed must be > 0"};
    }
    if (!(w[i].hover_s >= 0.0)) return MissionProblem{i, "hover_s", "hover time must be >= 0"};
    if (i > 0 && (w[i].p_W - w[i - 1].p_W).norm() < kSameWaypointM) {
      return MissionProblem{i, "p", "waypoint repeats the one before it"};
    }
  }
  if (spec.repeat == Repeat::kCyclic && (w[n - 1].p_W - w[0].p_W).norm() < kSameWaypointM) {
    return MissionProblem{n - 1, "p",
                          "last waypoint repeats the first; a cyclic mission returns to its "
                          "first waypoint by itself"};
  }
  if (spec.repeat == Repeat::kOnce && w[n - 1].speed_mps) {
    return MissionProblem{n - 1, "speed_mps",
                          "no segment leaves the last waypoint of a mission flown once"};
  }
  return std::nullopt;
}

namespace {

// The blends that pass node `node` after the cruise of `in` (which ends at
// `from`, at the segment's speed) up to the cruise of `out`: slowing down,
// the corner, speeding up (see mission_nodes.hpp).
void append_corner(Trajectory& traj, const Leg& in, const Leg& out, const NodePlan& node,
                   const Vector3d& from, double yaw, int wp) {
  const double s = node.scale;
  const Vector3d v1 = in.velocity(), v2 = out.velocity();
  Vector3d p = from;
  if (node.t_slow > 0.0) {
    const Vector3d q = p + in.u * (0.5 * (1.0 + s) * in.speed * node.t_slow);
    traj.append(piece(p, v1, q, s * v1, node.t_slow, yaw), PieceKind::kTransfer, wp);
    p = q;
  }
  const Vector3d r = out.from + out.u * (0.5 * s * out.speed * node.t_corner);
  traj.append(piece(p, s * v1, r, s * v2, node.t_corner, yaw), PieceKind::kTransfer, wp);
  if (node.t_speed_up > 0.0) {
    const Vector3d q = r + out.u * (0.5 * (1.0 + s) * out.speed * node.t_speed_up);
    traj.append(piece(r, s * v2, q, v2, node.t_speed_up, yaw), PieceKind::kTransfer, wp);
  }
}

// Plans a path through validated waypoints (see the header for the geometry).
Result<Trajectory> plan_path(const MissionSpec& spec, const VehicleLimits& limits,
                             const PlannerParams& planner, std::vector<SlowedWaypoint>* slowed) {
  const auto& w = spec.waypoints;
  const int n = static_cast<int>(w.size());
  const bool cyclic = spec.repeat == Repeat::kCyclic;
  const double yaw = spec.yaw_rad;
  auto planned = detail::plan_nodes(spec, limits, planner);
  if (!planned) return planned.error();
  const std::vector<Leg>& legs = planned->legs;
  const std::vector<NodePlan>& nodes = planned->nodes;
  const int m = static_cast<int>(legs.size());
  if (slowed) *slowed = planned->slowed;

  const Vector3d zero = Vector3d::Zero();
  Trajectory traj;
  // At most: a hover at the start, and per leg a start, a cruise, three
  // corner blends or a stop, and a hover.
  traj.reserve(1 + 6 * static_cast<size_t>(m));
  if (w[0].hover_s > 0.0)
    traj.append(line(w[0].p_W, zero, w[0].hover_s, yaw), PieceKind::kHover, 0);
  for (int k = 0; k < m; ++k) {
    const Leg& leg = legs[k];
    const NodePlan& start = nodes[k];
    const NodePlan& end = nodes[k + 1];
    const Vector3d v = leg.velocity();
    const Vector3d a = leg.from + leg.u * start.d_out;
    const Vector3d b = leg.to - leg.u * end.d_in;
    if (start.kind == NodeKind::kStop) {
      traj.append(piece(leg.from, zero, a, v, start.t_out, yaw), PieceKind::kTransfer, k % n);
    }
    const double cruise_len = leg.length - start.d_out - end.d_in;
    if (cruise_len > 1e-9) {
      traj.append(line(a, v, cruise_len / leg.speed, yaw), PieceKind::kCruise, k % n);
    }
    const int node = k + 1;
    const int wp = node % n;
    if (end.kind == NodeKind::kStop) {
      traj.append(piece(b, v, leg.to, zero, end.t_in, yaw), PieceKind::kTransfer, wp);
      const bool lap_end = cyclic && node == m;  // waypoint 0 hovers at the lap start
      if (w[wp].hover_s > 0.0 && !lap_end) {
        traj.append(line(leg.to, zero, w[wp].hover_s, yaw), PieceKind::kHover, wp);
      }
    } else if (end.kind == NodeKind::kCorner) {
      append_corner(traj, leg, legs[node], end, b, yaw, wp);
    }
  }
  return traj;
}

}  // namespace

Result<Trajectory> build_mission_trajectory(const MissionSpec& spec, const VehicleLimits& limits,
                                            const PlannerParams& planner,
                                            std::vector<SlowedWaypoint>* slowed) {
  if (auto problem = find_problem(spec)) {
    const std::string key =
        problem->waypoint >= 0
            ? "waypoints[" + std::to_string(problem->waypoint) + "]." + problem->key
            : problem->key;
    return Error{key + ": " + problem->message};
  }
  return plan_path(spec, limits, planner, slowed);
}

Result<Trajectory> build_straight_line(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                       double speed_mps, double yaw, const VehicleLimits& limits,
                                       const PlannerParams& planner) {
  if ((to - from).norm() < kSameWaypointM || !(speed_mps > 0.0)) {
    return Error{"a straight line needs two distinct points and a positive speed"};
  }
  MissionSpec spec;
  spec.name = "line";
  spec.cruise_speed_mps = speed_mps;
  spec.yaw_rad = yaw;
  spec.waypoints = {{from, 0.0, {}}, {to, 0.0, {}}};
  return plan_path(spec, limits, planner, nullptr);
}

}  // namespace aerie::guidance
