#include "aerie/guidance/mission.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aerie/guidance/velocity_blend.hpp"

namespace aerie::guidance {
namespace {

using Eigen::Vector3d;

constexpr double kSameWaypointM = 1e-3;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

struct Leg {
  Vector3d from, to, u;  // u: unit direction
  double length = 0.0, speed = 0.0;
  double d_start = 0.0, d_end = 0.0;  // lengths used by the fillets at each end
  [[nodiscard]] Vector3d velocity() const { return speed * u; }
};

// One fillet duration: the nominal one, stretched to the limits' minimum and
// shrunk to what the geometry allows; none when the two bounds cross.
std::optional<double> pick_duration(double nominal, double t_min, double t_max) {
  if (t_max < t_min) return std::nullopt;
  return std::clamp(nominal, t_min, t_max);
}

// "waypoints[k]", after "FILE:LINE: " when the mission was read from a file.
std::string waypoint_key(const MissionSpec& spec, int k) {
  const int line = spec.waypoints[static_cast<size_t>(k)].line;
  const std::string at =
      spec.source.empty() || line <= 0 ? "" : spec.source + ":" + std::to_string(line) + ": ";
  return at + "waypoints[" + std::to_string(k) + "]";
}

Error infeasible(const MissionSpec& spec, int waypoint, const std::string& what, double t_min,
                 double t_max) {
  return Error{waypoint_key(spec, waypoint) + ": " + what + " would need " + fmt(t_min) +
               " s under the vehicle's acceleration, jerk and tilt limits but only " + fmt(t_max) +
               " s fit; lower the speed, add a hover there or move the waypoints "
               "apart"};
}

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
          i, "p", "waypoint altitude " + fmt(w[i].p_W.z()) + " m is below the minimum of 0.5 m"};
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

// Plans a path through validated waypoints (see the header for the geometry).
Result<Trajectory> plan_path(const MissionSpec& spec, const VehicleLimits& limits,
                             const PlannerParams& planner) {
  const auto& w = spec.waypoints;
  const int n = static_cast<int>(w.size());
  const bool cyclic = spec.repeat == Repeat::kCyclic;
  const int m = cyclic ? n : n - 1;  // number of legs
  const double yaw = spec.yaw_rad;

  std::vector<Leg> legs(m);
  for (int k = 0; k < m; ++k) {
    Leg& leg = legs[k];
    leg.from = w[k].p_W;
    leg.to = w[(k + 1) % n].p_W;
    leg.length = (leg.to - leg.from).norm();
    leg.u = (leg.to - leg.from) / leg.length;
    leg.speed = w[k].speed_mps.value_or(spec.cruise_speed_mps);
    if (leg.speed > limits.max_speed_mps) {
      return Error{waypoint_key(spec, k) + ": segment speed " + fmt(leg.speed) +
                   " m/s exceeds the vehicle limit of " + fmt(limits.max_speed_mps) + " m/s"};
    }
  }
  // Node k joins leg k-1 and leg k; node 0 is the start and node m the end.
  auto is_stop = [&](int node) { return node == 0 || node == m || w[node % n].hover_s > 0.0; };
  std::vector<double> t_in(m + 1, 0.0), t_out(m + 1, 0.0);
  const Vector3d zero = Vector3d::Zero();
  for (int node = 0; node <= m; ++node) {
    const int wp = node % n;
    // A fillet may use at most half of each segment it touches.
    if (is_stop(node)) {
      if (node > 0) {
        const Leg& in = legs[node - 1];
        const double t_min = blend_min_duration(in.velocity(), zero, limits);
        const double t_max = in.length / in.speed;
        const auto t =
            pick_duration(blend_nominal_duration(in.velocity(), zero, planner), t_min, t_max);
        if (!t)
          return infeasible(spec, wp, "stopping from " + fmt(in.speed) + " m/s", t_min, t_max);
        t_in[node] = *t;
      }
      if (node < m) {
        const Leg& out = legs[node];
        const double t_min = blend_min_duration(zero, out.velocity(), limits);
        const double t_max = out.length / out.speed;
        const auto t =
            pick_duration(blend_nominal_duration(zero, out.velocity(), planner), t_min, t_max);
        if (!t) {
          return infeasible(spec, wp, "accelerating to " + fmt(out.speed) + " m/s", t_min, t_max);
        }
        t_out[node] = *t;
      }
      continue;
    }
    const Leg& in = legs[node - 1];
    const Leg& out = legs[node];
    const Vector3d v1 = in.velocity(), v2 = out.velocity();
    if ((v2 - v1).norm() < 1e-9) continue;  // straight on at the same speed: no fillet
    const double fit = std::min(in.length / in.speed, out.length / out.speed);
    const double t_tol = spec.corner_tolerance_m / blend_corner_offset_rate(v1, v2);
    const double t_min = blend_min_duration(v1, v2, limits);
    const double t_max = std::min(fit, t_tol);
    const auto t = pick_duration(blend_nominal_duration(v1, v2, planner), t_min, t_max);
    if (!t) {
      return infeasible(
          spec, wp,
          t_tol < fit
              ? "the turn within corner_tolerance_m = " + fmt(spec.corner_tolerance_m) + " m"
              : "the turn between its segments",
          t_min, t_max);
    }
    t_in[node] = t_out[node] = *t;
  }
  for (int k = 0; k < m; ++k) {
    legs[k].d_start = 0.5 * legs[k].speed * t_out[k];
    legs[k].d_end = 0.5 * legs[k].speed * t_in[k + 1];
  }

  Trajectory traj;
  // At most: a hover at the start, and per leg a start, a cruise, a stop or
  // fillet and a hover.
  traj.reserve(1 + 4 * static_cast<size_t>(m));
  if (w[0].hover_s > 0.0)
    traj.append(line(w[0].p_W, zero, w[0].hover_s, yaw), PieceKind::kHover, 0);
  for (int k = 0; k < m; ++k) {
    const Leg& leg = legs[k];
    const Vector3d v = leg.velocity();
    const Vector3d a = leg.from + leg.u * leg.d_start;
    const Vector3d b = leg.to - leg.u * leg.d_end;
    if (is_stop(k)) {
      traj.append(piece(leg.from, zero, a, v, t_out[k], yaw), PieceKind::kTransfer, k % n);
    }
    const double cruise_len = leg.length - leg.d_start - leg.d_end;
    if (cruise_len > 1e-9) {
      traj.append(line(a, v, cruise_len / leg.speed, yaw), PieceKind::kCruise, k % n);
    }
    const int node = k + 1;
    const int wp = node % n;
    if (is_stop(node)) {
      traj.append(piece(b, v, leg.to, zero, t_in[node], yaw), PieceKind::kTransfer, wp);
      const bool lap_end = cyclic && node == m;  // waypoint 0 hovers at the lap start
      if (w[wp].hover_s > 0.0 && !lap_end) {
        traj.append(line(leg.to, zero, w[wp].hover_s, yaw), PieceKind::kHover, wp);
      }
    } else if (t_in[node] > 0.0) {
      const Leg& next = legs[node];
      const Vector3d a_next = next.from + next.u * next.d_start;
      traj.append(piece(b, v, a_next, next.velocity(), t_in[node], yaw), PieceKind::kTransfer, wp);
    }
  }
  return traj;
}

}  // namespace

Result<Trajectory> build_mission_trajectory(const MissionSpec& spec, const VehicleLimits& limits,
                                            const PlannerParams& planner) {
  if (auto problem = find_problem(spec)) {
    const std::string key =
        problem->waypoint >= 0
            ? "waypoints[" + std::to_string(problem->waypoint) + "]." + problem->key
            : problem->key;
    return Error{key + ": " + problem->message};
  }
  return plan_path(spec, limits, planner);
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
  return plan_path(spec, limits, planner);
}

}  // namespace aerie::guidance
