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

/// Distance from x to the segment [a, b].
inline double distance_to_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + s * ab - x).norm();
}

}  // namespace aerie::guidance::testing
