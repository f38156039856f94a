#include "mission_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "aerie/guidance/velocity_blend.hpp"

namespace aerie::guidance::detail {
namespace {

using Eigen::Vector3d;

// Steps of the search for a corner's speed: scales 1, 63/64, ..., 1/64 are
// tried, and the interval below the first that fits is bisected.
constexpr int kScaleSteps = 64;
constexpr int kBisections = 40;
// A velocity change smaller than this is no change: the node is flown straight on.
constexpr double kSameVelocityMps = 1e-9;

// One blend duration: the nominal one, stretched to the limits' minimum and
// shrunk to what the geometry allows; none when the two bounds cross.
std::optional<double> pick_duration(double nominal, double t_min, double t_max) {
  if (!(t_max >= t_min)) return std::nullopt;
  return std::clamp(nominal, t_min, t_max);
}

// Whether a start (from rest) or a stop (to rest) at speed v fits in half the segment.
bool rest_fits(const Leg& leg, double v, bool at_start, const VehicleLimits& limits) {
  const Vector3d vel = v * leg.u;
  const Vector3d zero = Vector3d::Zero();
  const double t =
      at_start ? blend_min_duration(zero, vel, limits) : blend_min_duration(vel, zero, limits);
  return v * t <= leg.length;  // 0.5 v t <= 0.5 length
}

// The highest speed up to the commanded one at which the segment's starts and
// stops fit (the distance they need grows with the speed, so bisection finds it).
double segment_speed(const Leg& leg, bool stop_at_start, bool stop_at_end,
                     const VehicleLimits& limits) {
  auto fits = [&](double v) {
    return (!stop_at_start || rest_fits(leg, v, true, limits)) &&
           (!stop_at_end || rest_fits(leg, v, false, limits));
  };
  if (fits(leg.commanded_mps)) return leg.commanded_mps;
  double lo = 0.0, hi = leg.commanded_mps;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

// The corner between `in` and `out` cut at `scale` times the segments'
// speeds, with the blends down to and back up from that speed (none at scale
// 1); none if it does not fit. `offset_rate` is the corner's offset rate at
// the segments' own speeds; it scales with the speed.
std::optional<NodePlan> corner_at(double scale, const Leg& in, const Leg& out, double tolerance_m,
                                  double offset_rate, const VehicleLimits& limits,
                                  const PlannerParams& planner) {
  const double s = scale;
  const Vector3d v1 = in.velocity(), v2 = out.velocity();
  const Vector3d w1 = s * v1, w2 = s * v2;
  const bool slowed = s < 1.0;
  const double t_slow_min = slowed ? blend_min_duration(v1, w1, limits) : 0.0;
  const double t_up_min = slowed ? blend_min_duration(w2, v2, limits) : 0.0;
  // Half of each segment, less what the speed changes need at the least.
  const double room_in = 0.5 * in.length - 0.5 * (1.0 + s) * in.speed * t_slow_min;
  const double room_out = 0.5 * out.length - 0.5 * (1.0 + s) * out.speed * t_up_min;
  if (!(room_in > 0.0 && room_out > 0.0)) return std::nullopt;
  const double t_tol =
      offset_rate > 0.0 ? tolerance_m / (s * offset_rate) : std::numeric_limits<double>::infinity();
  const double t_max =
      std::min({t_tol, room_in / (0.5 * s * in.speed), room_out / (0.5 * s * out.speed)});
  const auto t_corner = pick_duration(blend_nominal_duration(w1, w2, planner),
                                      blend_min_duration(w1, w2, limits), t_max);
  if (!t_corner) return std::nullopt;

  NodePlan p;
  p.kind = NodeKind::kCorner;
  p.scale = s;
  p.t_corner = *t_corner;
  if (slowed) {
    // The speed changes take what the corner leaves of each half segment.
    const double left_in = 0.5 * in.length - 0.5 * s * in.speed * p.t_corner;
    const double left_out = 0.5 * out.length - 0.5 * s * out.speed * p.t_corner;
    p.t_slow = std::clamp(blend_nominal_duration(v1, w1, planner), t_slow_min,
                          std::max(t_slow_min, left_in / (0.5 * (1.0 + s) * in.speed)));
    p.t_speed_up = std::clamp(blend_nominal_duration(w2, v2, planner), t_up_min,
                              std::max(t_up_min, left_out / (0.5 * (1.0 + s) * out.speed)));
  }
  p.d_in = 0.5 * s * in.speed * p.t_corner + 0.5 * (1.0 + s) * in.speed * p.t_slow;
  p.d_out = 0.5 * s * out.speed * p.t_corner + 0.5 * (1.0 + s) * out.speed * p.t_speed_up;
  return p;
}

// The corner at the highest speed that fits, or none if no speed down to
// 1/64 of the segments' does (the corner then becomes a stop).
std::optional<NodePlan> plan_corner(const Leg& in, const Leg& out, double tolerance_m,
                                    const VehicleLimits& limits, const PlannerParams& planner) {
  const double rate = blend_corner_offset_rate(in.velocity(), out.velocity());
  auto at = [&](double s) { return corner_at(s, in, out, tolerance_m, rate, limits, planner); };
  if (auto p = at(1.0)) return p;
  for (int k = 1; k < kScaleSteps; ++k) {
    double lo = 1.0 - static_cast<double>(k) / kScaleSteps;
    if (!at(lo)) continue;
    double hi = 1.0 - static_cast<double>(k - 1) / kScaleSteps;
    for (int i = 0; i < kBisections; ++i) {
      const double mid = 0.5 * (lo + hi);
      (at(mid) ? lo : hi) = mid;
    }
    return at(lo);
  }
  return std::nullopt;
}

NodePlan plan_stop(const Leg* in, const Leg* out, const VehicleLimits& limits,
                   const PlannerParams& planner) {
  const Vector3d zero = Vector3d::Zero();
  NodePlan p;
  p.kind = NodeKind::kStop;
  // segment_speed() made both fit; the max() only guards the last rounding.
  if (in) {
    const double t_min = blend_min_duration(in->velocity(), zero, limits);
    p.t_in = std::clamp(blend_nominal_duration(in->velocity(), zero, planner), t_min,
                        std::max(t_min, in->length / in->speed));
    p.d_in = 0.5 * in->speed * p.t_in;
  }
  if (out) {
    const double t_min = blend_min_duration(zero, out->velocity(), limits);
    p.t_out = std::clamp(blend_nominal_duration(zero, out->velocity(), planner), t_min,
                         std::max(t_min, out->length / out->speed));
    p.d_out = 0.5 * out->speed * p.t_out;
  }
  return p;
}

}  // namespace

Result<NodeSet> plan_nodes(const MissionSpec& spec, const VehicleLimits& limits,
                           const PlannerParams& planner) {
  const auto& w = spec.waypoints;
  const int n = static_cast<int>(w.size());
  const int m = spec.repeat == Repeat::kCyclic ? n : n - 1;  // number of legs
  NodeSet set;
  set.legs.resize(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    Leg& leg = set.legs[static_cast<size_t>(k)];
    leg.from = w[static_cast<size_t>(k)].p_W;
    leg.to = w[static_cast<size_t>((k + 1) % n)].p_W;
    leg.length = (leg.to - leg.from).norm();
    leg.u = (leg.to - leg.from) / leg.length;
    leg.commanded_mps = w[static_cast<size_t>(k)].speed_mps.value_or(spec.cruise_speed_mps);
    if (leg.commanded_mps > limits.max_speed_mps) {
      return Error{waypoint_key(spec, k) + ": segment speed " + format_number(leg.commanded_mps) +
                   " m/s exceeds the vehicle limit of " + format_number(limits.max_speed_mps) +
                   " m/s"};
    }
  }
  // Node k joins leg k-1 and leg k; node 0 is the start and node m the end.
  std::vector<char> stop(static_cast<size_t>(m + 1), 0);
  for (int node = 0; node <= m; ++node) {
    stop[static_cast<size_t>(node)] = node == 0 || node == m || w[node % n].hover_s > 0.0;
  }
  std::vector<char> planned_stop = stop;
  set.nodes.assign(static_cast<size_t>(m + 1), NodePlan{});
  // A corner that no speed fits becomes a stop, which may slow its segments
  // and so change the corners at their other ends: repeat until none changes
  // (at most once per waypoint, since stops are only ever added).
  for (bool changed = true; changed;) {
    changed = false;
    for (int k = 0; k < m; ++k) {
      Leg& leg = set.legs[static_cast<size_t>(k)];
      leg.speed = segment_speed(leg, stop[k], stop[k + 1], limits);
      if (!(leg.speed > 0.0)) {
        return Error{waypoint_key(spec, k) +
                     ": the segment leaving it is too short to start and stop on at any speed"};
      }
    }
    for (int node = 1; node < m; ++node) {
      if (stop[node]) continue;
      const Leg& in = set.legs[static_cast<size_t>(node - 1)];
      const Leg& out = set.legs[static_cast<size_t>(node)];
      NodePlan& plan = set.nodes[static_cast<size_t>(node)];
      if ((out.velocity() - in.velocity()).norm() < kSameVelocityMps) {
        plan = NodePlan{};  // straight on at the same speed: no blend
      } else if (auto corner = plan_corner(in, out, spec.corner_tolerance_m, limits, planner)) {
        plan = *corner;
      } else {
        stop[node] = 1;
        changed = true;
      }
    }
  }
  for (int node = 0; node <= m; ++node) {
    if (!stop[node]) continue;
    const Leg* in = node > 0 ? &set.legs[static_cast<size_t>(node - 1)] : nullptr;
    const Leg* out = node < m ? &set.legs[static_cast<size_t>(node)] : nullptr;
    set.nodes[static_cast<size_t>(node)] = plan_stop(in, out, limits, planner);
  }

  // What was flown slower than asked, in waypoint order.
  for (int k = 0; k < m; ++k) {
    const Leg& leg = set.legs[static_cast<size_t>(k)];
    if (k > 0 && !planned_stop[k]) {
      const Leg& in = set.legs[static_cast<size_t>(k - 1)];
      const NodePlan& node = set.nodes[static_cast<size_t>(k)];
      if (stop[k]) {
        set.slowed.push_back({k, in.commanded_mps, 0.0, SlowReason::kStop});
      } else if (node.kind == NodeKind::kCorner && node.scale < 1.0) {
        set.slowed.push_back({k, in.commanded_mps, node.scale * in.speed, SlowReason::kCorner});
      }
    }
    if (leg.speed < leg.commanded_mps) {
      set.slowed.push_back({k, leg.commanded_mps, leg.speed, SlowReason::kShortSegment});
    }
  }
  return set;
}

}  // namespace aerie::guidance::detail
