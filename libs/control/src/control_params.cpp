#include "aerie/control/control_params.hpp"

#include <cmath>

#include "aerie/control/mixer.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/geometry/vector_params.hpp"

namespace aerie::control {

using params::Bounds;

double gain_for_bandwidth(double bandwidth, double tau) {
  const double w = bandwidth;
  return -tau * w * w + w * std::sqrt(2.0 * tau * tau * w * w + 1.0);
}

Eigen::Vector3d rate_gains_for(double tilt_bandwidth, double yaw_bandwidth, double motor_tau) {
  const double tilt = gain_for_bandwidth(tilt_bandwidth, motor_tau);
  return {tilt, tilt, gain_for_bandwidth(yaw_bandwidth, motor_tau)};
}

void ControlParams::derive_gains() {
  rate_gain = rate_gains_for(body_rate_bandwidth_radps, yaw_rate_bandwidth_radps,
                             plant.motor_time_constant_s);
  attitude_gain = gain_for_bandwidth(attitude_bandwidth_radps, 1.0 / body_rate_bandwidth_radps);
  yaw_gain = gain_for_bandwidth(yaw_bandwidth_radps, 1.0 / yaw_rate_bandwidth_radps);
}

double ControlParams::rotor_thrust(double w) const {
  return motor_map[0] * w * w + motor_map[1] * w + motor_map[2];
}

double ControlParams::rotor_speed_for(double thrust) const {
  // Positive root of k2 w^2 + k1 w + (k0 - T) = 0.
  const double a = motor_map[0], b = motor_map[1], c = motor_map[2] - thrust;
  const double disc = std::max(0.0, b * b - 4.0 * a * c);
  return std::max(0.0, (-b + std::sqrt(disc)) / (2.0 * a));
}

namespace {}  // namespace

ControlParams ControlParams::read(const params::Reader& root, double gravity_mps2) {
  ControlParams p;
  p.gravity_mps2 = gravity_mps2;
  // The plant: the same airframe the simulator flies (the sim reads and checks
  // the rest of these sections).
  const params::Reader airframe = root.section("airframe");
  p.plant.mass_kg = airframe.number("mass_kg", Bounds::positive());
  p.plant.inertia_kgm2 = geometry::read_vector3(airframe, "inertia_kgm2");
  const params::Reader rotors = root.section("rotors");
  const auto layout = rotors.list("layout", 4);
  for (size_t i = 0; i < 4 && i < layout.size(); ++i) {
    p.plant.rotor_p_B[i] = geometry::read_vector3(layout[i], "p");
    p.plant.rotor_spin[i] = layout[i].choice("spin", {"ccw", "cw"}) == "ccw" ? 1.0 : -1.0;
  }
  p.plant.moment_coefficient_m = rotors.number("moment_coefficient_m", Bounds::positive());
  p.plant.motor_time_constant_s = 0.5 * (rotors.number("time_constant_up_s", Bounds::positive()) +
                                         rotors.number("time_constant_down_s", Bounds::positive()));
  if (!Mixer(p).symmetric()) {
    rotors.fail("layout", "the mixer needs a symmetric layout (equal thrust per rotor in hover)");
  }
  const params::Reader aero = root.section("aero");
  p.plant.drag_area_m2 = geometry::read_vector3(aero, "body_drag_area_m2");
  p.plant.air_density_kgpm3 = aero.number("air_density_kgpm3", Bounds::positive());

  const params::Reader c = root.section("control");
  {
    const params::Reader rates = c.section("rates_hz");
    p.translation_rate_hz = rates.number("translation", Bounds::closed(10, 2000));
    p.attitude_rate_hz = rates.number("attitude", Bounds::closed(10, 2000));
    p.body_rate_rate_hz = rates.number("body_rate", Bounds::closed(10, 2000));
    rates.finish();
  }
  {
    const params::Reader t = c.section("translation");
    p.translation_bandwidth_radps = t.number("bandwidth_radps", Bounds::positive());
    p.translation_feedback_radps = t.number("feedback_pole_radps", Bounds::positive());
    p.integral_limit_mps2 = t.number("integral_limit_mps2", Bounds::non_negative());
    p.tilt_max_rad = geometry::deg_to_rad(t.number("tilt_max_deg", Bounds::open_closed(0, 60)));
    p.max_vertical_accel_mps2 = t.number("max_vertical_accel_mps2", Bounds::positive());
    t.finish();
  }
  {
    const params::Reader a = c.section("attitude");
    p.attitude_bandwidth_radps = a.number("bandwidth_radps", Bounds::positive());
    p.yaw_bandwidth_radps = a.number("yaw_bandwidth_radps", Bounds::positive());
    p.max_rate_radps = a.number("max_rate_radps", Bounds::positive());
    a.finish();
  }
  {
    const params::Reader b = c.section("body_rate");
    p.body_rate_bandwidth_radps = b.number("bandwidth_radps", Bounds::positive());
    p.yaw_rate_bandwidth_radps = b.number("yaw_bandwidth_radps", Bounds::positive());
    p.trim_torque_time_s = b.number("trim_torque_time_s", Bounds::positive());
    b.finish();
  }
  {
    const params::Reader m = c.section("mixer");
    const auto map = m.numbers("motor_map", 3);
    p.motor_map = {map[0], map[1], map[2]};
    if (!(p.motor_map[0] > 0.0)) m.fail("motor_map", "the quadratic coefficient must be > 0");
    p.min_rotor_speed_radps = m.number("min_rotor_speed_radps", Bounds::non_negative());
    p.max_rotor_speed_radps = m.number("max_rotor_speed_radps", Bounds::positive());
    if (p.max_rotor_speed_radps <= p.min_rotor_speed_radps) {
      m.fail("max_rotor_speed_radps", "must be above min_rotor_speed_radps");
    }
    m.finish();
  }
  {
    const params::Reader e = c.section("emergency");
    p.emergency_descent_mps = e.number("descent_speed_mps", Bounds::positive());
    p.emergency_drop_fraction = e.number("drop_fraction", Bounds::open_closed(0, 0.9));
    p.touchdown_specific_force_mps2 = e.number("touchdown_specific_force_mps2", Bounds::positive());
    e.finish();
  }
  p.derive_gains();
  if (p.translation_bandwidth_radps >= p.attitude_bandwidth_radps ||
      p.attitude_bandwidth_radps >= p.body_rate_bandwidth_radps) {
    c.fail("the loop bandwidths must increase inwards: translation < attitude < body_rate");
  }
  if (p.yaw_bandwidth_radps >= p.yaw_rate_bandwidth_radps) {
    c.fail(
        "the yaw bandwidths must increase inwards: attitude.yaw_bandwidth_radps < "
        "body_rate.yaw_bandwidth_radps");
  }
  c.finish();
  return p;
}

}  // namespace aerie::control
