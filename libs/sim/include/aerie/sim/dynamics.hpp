#pragma once
/// Rigid-body dynamics of the quadrotor: 6 DOF body, four rotors with
/// first-order speed dynamics, thrust and drag torque quadratic in rotor speed,
/// rotor (blade-flapping/induced) drag and body drag against the air, so wind
/// acts through drag; gyroscopic and reaction torques of the rotors; and four
/// spring-damper feet with regularised Coulomb friction on a level ground.
/// Integrated with classical RK4.
///
/// Equations (body B = FLU at the centre of mass, world W = ENU):
///   m a_W = R (sum F_i + F_body) + sum F_foot - m g e_z
///   I dw/dt = tau - w x (I w + h_rotors) - dh_rotors/dt,  h = sum spin_i J_r w_i e_z
///   F_i = k_f w_i^2 e_z - c_rd w_i v_air,inplane,  tau_z,i = -spin_i k_m k_f w_i^2
/// (rotor drag as in RotorS, Furrer et al. 2016; body drag quadratic per axis).

#include <Eigen/Geometry>
#include <array>

#include "aerie/sim/vehicle_model.hpp"

namespace aerie::sim {

struct BodyState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
  std::array<double, 4> rotor_speed_radps{};  ///< magnitudes, >= 0
};

struct DynamicsInput {
  /// Speed each motor drives its rotor towards (already saturated) [rad/s].
  std::array<double, 4> rotor_target_radps{};
  /// Each rotor's thrust (and drag torque) relative to a sound propeller.
  std::array<double, 4> thrust_scale{1.0, 1.0, 1.0, 1.0};
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();
  double ground_z_m = 0.0;
};

/// Everything the derivative computes, for sensors and bookkeeping.
struct BodyRates {
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();     ///< acceleration [m/s^2]
  Eigen::Vector3d dw_WB_B = Eigen::Vector3d::Zero();  ///< angular acceleration [rad/s^2]
  std::array<double, 4> rotor_accel{};                ///< [rad/s^2]
  Eigen::Vector3d contact_force_W = Eigen::Vector3d::Zero();
  int feet_in_contact = 0;
};

class Dynamics {
 public:
  Dynamics(const VehicleModel& model, double gravity_mps2);

  /// Advances `s` by dt with RK4; the input is held constant over the step.
  void step(BodyState& s, const DynamicsInput& in, double dt) const;

  /// Accelerations at a state (the derivative of the ODE).
  [[nodiscard]] BodyRates rates(const BodyState& s, const DynamicsInput& in) const;

  /// Specific force (what an accelerometer at B measures), in B [m/s^2].
  [[nodiscard]] Eigen::Vector3d specific_force_B(const BodyState& s, const BodyRates& r) const;

  /// Mechanical power the rotors absorb from the motors [W].
  [[nodiscard]] double rotor_power_w(const BodyState& s, const BodyRates& r) const;

  [[nodiscard]] const VehicleModel& model() const { return model_; }
  [[nodiscard]] double gravity() const { return g_; }

 private:
  VehicleModel model_;
  double g_;
  Eigen::Vector3d inv_inertia_;
};

}  // namespace aerie::sim
