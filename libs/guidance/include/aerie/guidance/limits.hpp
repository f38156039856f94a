#pragma once
/// The vehicle's kinematic limits that every planned trajectory respects, and
/// the planner's own tuning. Both come from the vehicle YAML (`limits:` and
/// `guidance:` sections).

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {

struct VehicleLimits {
  friend bool operator==(const VehicleLimits&, const VehicleLimits&) = default;
  double max_speed_mps = 5.0;
  double max_accel_mps2 = 3.0;
  double max_jerk_mps3 = 10.0;
  double max_tilt_rad = geometry::deg_to_rad(20.0);  ///< tilt of the thrust vector from vertical
  double max_yaw_rate_radps = geometry::deg_to_rad(45.0);

  /// Reads the `limits` section (keys `max_speed_mps`, `max_accel_mps2`,
  /// `max_jerk_mps3`, `max_tilt_deg`, `max_yaw_rate_dps`) and finishes it.
  [[nodiscard]] static VehicleLimits read(const params::Reader& section);
};

struct PlannerParams {
  friend bool operator==(const PlannerParams&, const PlannerParams&) = default;
  /// Peak acceleration the planner aims for when it sizes a fillet, start or
  /// stop; the duration is then stretched or shrunk only as far as the corner
  /// tolerance, the segment lengths and the vehicle limits require [m/s^2].
  double nominal_accel_mps2 = 1.0;
  /// Peak jerk aimed for in the same pieces; it keeps small velocity changes
  /// from becoming short, snappy kicks [m/s^3].
  double nominal_jerk_mps3 = 2.0;

  /// Reads the `guidance` section (keys `nominal_accel_mps2`,
  /// `nominal_jerk_mps3`) and finishes it.
  [[nodiscard]] static PlannerParams read(const params::Reader& section,
                                          const VehicleLimits& limits);
};

}  // namespace aerie::guidance
