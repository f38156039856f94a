#include "aerie/guidance/limits.hpp"

#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {

using params::Bounds;

VehicleLimits VehicleLimits::read(const params::Reader& r) {
  VehicleLimits l;
  l.max_speed_mps = r.number("max_speed_mps", Bounds::positive());
  l.max_accel_mps2 = r.number("max_accel_mps2", Bounds::positive());
  l.max_jerk_mps3 = r.number("max_jerk_mps3", Bounds::positive());
  l.max_tilt_rad = geometry::deg_to_rad(r.number("max_tilt_deg", Bounds::open_closed(0, 60)));
  l.max_yaw_rate_radps = geometry::deg_to_rad(r.number("max_yaw_rate_dps", Bounds::positive()));
  r.finish();
  return l;
}

PlannerParams PlannerParams::read(const params::Reader& r, const VehicleLimits& limits) {
  PlannerParams p;
  p.nominal_accel_mps2 = r.number("nominal_accel_mps2", Bounds::positive());
  if (p.nominal_accel_mps2 > limits.max_accel_mps2) {
    r.fail("nominal_accel_mps2", "must not exceed limits.max_accel_mps2");
  }
  p.nominal_jerk_mps3 = r.number("nominal_jerk_mps3", Bounds::positive());
  if (p.nominal_jerk_mps3 > limits.max_jerk_mps3) {
    r.fail("nominal_jerk_mps3", "must not exceed limits.max_jerk_mps3");
  }
  r.finish();
  return p;
}

}  // namespace aerie::guidance
