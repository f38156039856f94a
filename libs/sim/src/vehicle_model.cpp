#include "aerie/sim/vehicle_model.hpp"

#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "aerie/geometry/vector_params.hpp"

namespace aerie::sim {

using params::Bounds;

double VehicleModel::hover_speed_radps(double g) const {
  return std::sqrt(mass_kg * g / (4.0 * thrust_coefficient));
}

namespace {}  // namespace

VehicleModel read_vehicle_model(const params::Reader& root) {
  VehicleModel m;
  {
    const params::Reader a = root.section("airframe");
    m.mass_kg = a.number("mass_kg", Bounds::positive());
    m.inertia_kgm2 = geometry::read_vector3(a, "inertia_kgm2", Bounds::positive());
    a.finish();
  }
  {
    const params::Reader r = root.section("rotors");
    const auto layout = r.list("layout", 4);
    if (layout.size() != 4) r.fail("layout", "expected exactly 4 rotors (a quadrotor)");
    double spin_sum = 0.0;
    for (size_t i = 0; i < 4; ++i) {
      m.rotors[i].p_B = geometry::read_vector3(layout[i], "p");
      m.rotors[i].spin = layout[i].choice("spin", {"ccw", "cw"}) == "ccw" ? 1.0 : -1.0;
      layout[i].finish();
      spin_sum += m.rotors[i].spin;
    }
    if (spin_sum != 0.0) r.fail("layout", "expected two cw and two ccw rotors");
    m.thrust_coefficient = r.number("thrust_coefficient", Bounds::positive());
    m.moment_coefficient_m = r.number("moment_coefficient_m", Bounds::positive());
    m.time_constant_up_s = r.number("time_constant_up_s", Bounds::positive());
    m.time_constant_down_s = r.number("time_constant_down_s", Bounds::positive());
    m.max_speed_radps = r.number("max_speed_radps", Bounds::positive());
    m.nominal_voltage_v = r.number("nominal_voltage_v", Bounds::positive());
    m.rotor_inertia_kgm2 = r.number("inertia_kgm2", Bounds::non_negative());
    m.rotor_drag_coefficient = r.number("drag_coefficient", Bounds::non_negative());
    m.motor_efficiency = r.number("motor_efficiency", Bounds::open_closed(0.0, 1.0));
    m.pole_pairs = static_cast<int>(r.integer("pole_pairs", Bounds::closed(1, 50)));
    r.finish();
  }
  {
    const params::Reader a = root.section("aero");
    m.drag_area_m2 = geometry::read_vector3(a, "body_drag_area_m2", Bounds::non_negative());
    m.air_density_kgpm3 = a.number("air_density_kgpm3", Bounds::positive());
    a.finish();
  }
  {
    const params::Reader c = root.section("contact");
    const auto feet = c.list("feet", 4);
    if (feet.size() != 4) c.fail("feet", "expected exactly 4 feet");
    for (size_t i = 0; i < 4; ++i) {
      m.feet_B[i] = geometry::read_vector3(feet[i], "p");
      if (m.feet_B[i].z() >= 0.0) feet[i].fail("p", "a foot must be below the body origin (z < 0)");
      feet[i].finish();
    }
    m.contact_stiffness_npm = c.number("stiffness_npm", Bounds::positive());
    m.contact_damping_nspm = c.number("damping_nspm", Bounds::non_negative());
    m.friction_coefficient = c.number("friction", Bounds::non_negative());
    m.crash_impact_mps = c.number("crash_impact_mps", Bounds::positive());
    m.crash_tilt_rad =
        geometry::deg_to_rad(c.number("crash_tilt_deg", Bounds::open_closed(0, 180)));
    c.finish();
  }
  return m;
}

}  // namespace aerie::sim
