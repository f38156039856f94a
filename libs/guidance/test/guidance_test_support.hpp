#pragma once
// Shared fixtures of the guidance tests.

#include <algorithm>
#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/mission.hpp"

namespace aerie::guidance::testing {

inline VehicleLimits pelican_limits() {
  VehicleLimits l;
  l.max_speed_mps = 5.0;
  l.max_accel_mps2 = 3.0;
  l.max_jerk_mps3 = 10.0;
  l.max_tilt_rad = geometry::deg_to_rad(20.0);
  l.max_yaw_rate_radps = geometry::deg_to_rad(45.0);
  return l;
}

inline PlannerParams planner() {
  return PlannerParams{1.0, 2.0};
}

/// The mission of the example file.
inline MissionSpec field_survey() {
  MissionSpec m;
  m.name = "field-survey";
  m.cruise_speed_mps = 2.0;
  m.waypoints = {{{0, 0, 10}, 5.0, {}},
                 {{20, 0, 10}, 0.0, {}},
                 {{20, 20, 10}, 0.0, 1.5},
                 {{0, 20, 10}, 3.0, {}}};
  return m;
}

/// A tight lawnmower, config/missions/zigzag-tight.yaml: 30 m passes 6 m apart
/// at 2.5 m/s, corners within 1 m. No corner fits at 2.5 m/s.
inline MissionSpec tight_zigzag() {
  MissionSpec m;
  m.name = "zigzag-tight";
  m.cruise_speed_mps = 2.5;
  m.corner_tolerance_m = 1.0;
  m.waypoints = {{{0, 0, 10}, 2.0, {}},   {{30, 0, 10}, 0.0, {}}, {{30, 6, 10}, 0.0, {}},
                 {{0, 6, 10}, 0.0, {}},   {{0, 12, 10}, 0.0, {}}, {{30, 12, 10}, 0.0, {}},
                 {{30, 18, 10}, 0.0, {}}, {{0, 18, 10}, 2.0, {}}};
  return m;
}

/// A U-turn over a 0.5 m cross segment at 3 m/s: no speed cuts either corner,
/// so both become stops, and the cross segment is too short for 3 m/s.
inline MissionSpec short_u_turn() {
  MissionSpec m;
  m.name = "short-u-turn";
  m.cruise_speed_mps = 3.0;
  m.waypoints = {{{0, 0, 10}, 0.0, {}},
                 {{20, 0, 10}, 0.0, {}},
                 {{20, 0.5, 10}, 0.0, {}},
                 {{0, 0.5, 10}, 0.0, {}}};
  return m;
}

/// Distance from x to the segment [a, b].
inline double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + s * ab - x).norm();
}

}  // namespace aerie::guidance::testing
