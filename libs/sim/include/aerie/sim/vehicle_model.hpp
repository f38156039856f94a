#pragma once
/// Physical parameters of the simulated quadrotor, read from the sections
/// `airframe`, `rotors`, `aero` and `contact` of the vehicle YAML. The default
/// vehicle's numbers and their sources are in config/vehicles/pelican.yaml.

#include <Eigen/Core>
#include <array>

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::sim {

struct Rotor {
  friend bool operator==(const Rotor&, const Rotor&) = default;
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< hub position in B [m]
  double spin = 1.0;  ///< +1: counter-clockwise seen from above (angular velocity +z_B)
};

struct VehicleModel {
  friend bool operator==(const VehicleModel&, const VehicleModel&) = default;
  // airframe
  double mass_kg = 1.65;
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d(0.0165, 0.0165, 0.033);  ///< principal, about B

  // rotors: thrust T = k_f w^2 along z_B, drag torque -spin k_m T about z_B
  /// Front, left, back, right ("+" layout), 0.21 m out and 0.05 m up.
  std::array<Rotor, 4> rotors{Rotor{Eigen::Vector3d(0.21, 0.0, 0.05), -1.0},
                              Rotor{Eigen::Vector3d(0.0, 0.21, 0.05), 1.0},
                              Rotor{Eigen::Vector3d(-0.21, 0.0, 0.05), -1.0},
                              Rotor{Eigen::Vector3d(0.0, -0.21, 0.05), 1.0}};
  double thrust_coefficient = 9.9865e-6;  ///< k_f [N/(rad/s)^2]
  double moment_coefficient_m = 0.016;    ///< k_m [N m per N of thrust]
  double time_constant_up_s = 0.0125;
  double time_constant_down_s = 0.025;
  double max_speed_radps = 838.0;  ///< at the nominal battery voltage
  double nominal_voltage_v = 11.1;
  double rotor_inertia_kgm2 = 6e-5;            ///< rotor + motor bell about its axis
  double rotor_drag_coefficient = 8.06428e-5;  ///< [N/((rad/s)(m/s))], in-plane airspeed
  double motor_efficiency = 0.75;              ///< mechanical / electrical power
  int pole_pairs = 7;  ///< back-EMF zero crossings = 2 pole_pairs per revolution

  // aerodynamics of the body: F = -1/2 rho CdA |v| v per body axis (air-relative)
  Eigen::Vector3d drag_area_m2 = Eigen::Vector3d(0.02, 0.02, 0.08);
  double air_density_kgpm3 = 1.225;

  // ground contact: spring-damper feet with Coulomb friction
  std::array<Eigen::Vector3d, 4> feet_B{
      Eigen::Vector3d(0.15, 0.15, -0.12), Eigen::Vector3d(-0.15, 0.15, -0.12),
      Eigen::Vector3d(-0.15, -0.15, -0.12), Eigen::Vector3d(0.15, -0.15, -0.12)};
  double contact_stiffness_npm = 2000.0;  ///< per foot
  double contact_damping_nspm = 40.0;     ///< per foot
  double friction_coefficient = 0.6;
  double crash_impact_mps = 3.0;  ///< foot touchdown speed above which it is a crash
  double crash_tilt_rad = geometry::deg_to_rad(60.0);  ///< tilt on the ground: tipped over

  [[nodiscard]] double thrust_to_weight(double g) const {
    return 4.0 * thrust_coefficient * max_speed_radps * max_speed_radps / (mass_kg * g);
  }
  /// Rotor speed at which the four rotors together lift the vehicle [rad/s].
  [[nodiscard]] double hover_speed_radps(double g) const;
};

/// Reads `airframe`, `rotors`, `aero` and `contact` from the vehicle file's root.
[[nodiscard]] VehicleModel read_vehicle_model(const params::Reader& root);

}  // namespace aerie::sim
