#pragma once
/// Parameters of the control cascade (paper §6), from the vehicle YAML: the
/// plant the controllers assume (`airframe`, `rotors`) and their own tuning
/// (`control`). Gains are derived from the configured loop bandwidths, so the
/// YAML states intent (rad/s) rather than raw gains; docs/control.md gives
/// the derivations and the measured bandwidths.

#include <Eigen/Core>
#include <array>

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::control {

/// What the controllers know about the vehicle.
struct PlantModel {
  friend bool operator==(const PlantModel&, const PlantModel&) = default;
  double mass_kg = 1.65;
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d(0.0165, 0.0165, 0.033);
  /// Hub positions in B [m]: front, left, back, right.
  std::array<Eigen::Vector3d, 4> rotor_p_B{
      Eigen::Vector3d(0.21, 0.0, 0.05), Eigen::Vector3d(0.0, 0.21, 0.05),
      Eigen::Vector3d(-0.21, 0.0, 0.05), Eigen::Vector3d(0.0, -0.21, 0.05)};
  std::array<double, 4> rotor_spin{-1.0, 1.0, -1.0, 1.0};  ///< +1 counter-clockwise from above
  double moment_coefficient_m = 0.016;                     ///< yaw torque per thrust [m]
  Eigen::Vector3d drag_area_m2 = Eigen::Vector3d(0.02, 0.02, 0.08);  ///< body C_d A
  double air_density_kgpm3 = 1.225;
  double motor_time_constant_s = 0.5 * (0.0125 + 0.025);  ///< mean of spin-up and spin-down
};

/// The loop gain K that gives a loop K / (s (tau s + 1)) -- an integrator
/// behind a first-order lag tau, the shape of each loop of the cascade with the
/// next-inner loop (or the motors) as the lag -- a closed-loop -3 dB bandwidth
/// of `bandwidth` [rad/s]: from |K / (K - tau w^2 + j w)|^2 = 1/2,
///   K = -tau w^2 + w sqrt(2 tau^2 w^2 + 1).
[[nodiscard]] double gain_for_bandwidth(double bandwidth, double tau);

/// The body-rate loop's gains per axis: roll and pitch at `tilt_bandwidth`,
/// yaw at `yaw_bandwidth`, each behind the motors' lag `motor_tau`.
[[nodiscard]] Eigen::Vector3d rate_gains_for(double tilt_bandwidth, double yaw_bandwidth,
                                             double motor_tau);

struct ControlParams {
  friend bool operator==(const ControlParams&, const ControlParams&) = default;
  PlantModel plant;
  double gravity_mps2 = 9.80665;

  // Rates of the three loops [Hz].
  double translation_rate_hz = 100.0;
  double attitude_rate_hz = 250.0;
  double body_rate_rate_hz = 500.0;

  // Translation: reference prefilter and PID, both placed at the bandwidth.
  double translation_bandwidth_radps = 1.5;
  double translation_feedback_radps = 1.5;           ///< triple pole of the PID loop
  double integral_limit_mps2 = 2.0;                  ///< anti-windup clamp of the integral action
  double tilt_max_rad = geometry::deg_to_rad(20.0);  ///< thrust-vector cone half-angle
  double max_vertical_accel_mps2 = 4.0;              ///< clamp on |a_z| demanded

  // Attitude (tilt-prioritised quaternion controller).
  double attitude_bandwidth_radps = 6.0;
  double yaw_bandwidth_radps = 2.5;
  double max_rate_radps = 4.0;  ///< clamp on commanded body rates

  // Body rates (feedback linearising).
  double body_rate_bandwidth_radps = 40.0;
  /// Yaw-rate bandwidth: yaw torque comes from rotor drag, about 25 times
  /// weaker per unit of rotor speed than roll/pitch torque, so a fast yaw-rate
  /// loop turns gyro noise into large rotor-speed swings (lost spin-up power)
  /// while the yaw attitude loop above it only needs a few rad/s.
  double yaw_rate_bandwidth_radps = 12.0;
  /// Time constant of the low-passed rate-loop torque held while the gyro
  /// measures nothing (FlightController::rate_step).
  double trim_torque_time_s = 1.0;

  // Loop gains derived from the bandwidths (see gain_for_bandwidth and
  // derive_gains); read() derives them again from the file's bandwidths.
  Eigen::Vector3d rate_gain = rate_gains_for(body_rate_bandwidth_radps, yaw_rate_bandwidth_radps,
                                             plant.motor_time_constant_s);  ///< per body axis
  double attitude_gain =
      gain_for_bandwidth(attitude_bandwidth_radps, 1.0 / body_rate_bandwidth_radps);
  double yaw_gain = gain_for_bandwidth(yaw_bandwidth_radps, 1.0 / yaw_rate_bandwidth_radps);

  // Mixer and motor map: thrust = k2 w^2 + k1 w + k0 per rotor.
  std::array<double, 3> motor_map{9.9865e-6, 0.0, 0.0};
  double min_rotor_speed_radps = 150.0;  ///< idle speed while armed in flight
  double max_rotor_speed_radps = 790.0;  ///< usable maximum (below the motors' limit)

  // Emergency landing controller (state estimate lost).
  double emergency_descent_mps = 2.0;
  double emergency_drop_fraction = 0.25;        ///< thrust cut while accelerating down
  double touchdown_specific_force_mps2 = 15.0;  ///< impact seen by the accelerometer

  /// Sets the loop gains from the bandwidths: each loop sees the next-inner
  /// one (or the motors) as a first-order lag of 1/bandwidth.
  void derive_gains();

  /// Rotor thrust at a speed [N] and the speed for a thrust [rad/s].
  [[nodiscard]] double rotor_thrust(double w) const;
  [[nodiscard]] double rotor_speed_for(double thrust) const;

  /// Reads `airframe` and `rotors` (the plant) and `control` (finished).
  [[nodiscard]] static ControlParams read(const params::Reader& root, double gravity_mps2);
};

}  // namespace aerie::control
