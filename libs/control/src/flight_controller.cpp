#include "aerie/control/flight_controller.hpp"

#include "aerie/geometry/rotation.hpp"

namespace aerie::control {

FlightController::FlightController(const ControlParams& p)
    : p_(p),
      translation_(p),
      attitude_(p),
      rate_(p),
      mixer_(p),
      emergency_(p),
      hover_(p.gravity_mps2) {}

void FlightController::arm_idle() {
  armed_ = true;
  idle_ = true;
}

void FlightController::arm(const msgs::StateEstimate& s) {
  armed_ = true;
  idle_ = false;
  translation_.reset(s);
  att_sp_ = msgs::AttitudeSetpoint{};
  att_sp_.thrust_W.setZero();
  rate_sp_ = msgs::RateSetpoint{};
  emergency_ = EmergencyLandingController(p_);
  trim_torque_.setZero();
  last_rate_t_.reset();
}

void FlightController::disarm() {
  armed_ = false;
  idle_ = false;
}

void FlightController::translation_step(const msgs::TrajectoryPoint& ref,
                                        const Eigen::Vector3d& w_ff_B, const msgs::StateEstimate& s,
                                        double dt) {
  if (!armed_ || idle_ || emergency_.engaged()) return;
  att_sp_ = translation_.update(ref, s, dt);
  att_sp_.w_ff_B = w_ff_B;
  hover_.update(att_sp_.thrust_W, translation_.filtered_acceleration().z(), dt);
}

void FlightController::attitude_step(Timestamp t, const Eigen::Quaterniond& q_WB, double f_z_B) {
  if (!armed_ || idle_) return;
  if (emergency_.engaged()) att_sp_ = emergency_.update(t, f_z_B);
  rate_sp_ = attitude_.update(att_sp_, q_WB);
}

msgs::MotorCommand FlightController::rate_step(Timestamp t, const Eigen::Vector3d& w_B,
                                               bool rates_measured) {
  msgs::MotorCommand cmd;
  cmd.t = t;
  if (!armed_ || (emergency_.engaged() && emergency_.touched_down())) {
    armed_ = false;
    return cmd;  // all zero: motors off
  }
  if (idle_) {
    cmd.rotor_speed_radps.fill(p_.min_rotor_speed_radps);
    return cmd;
  }
  // Without a measured rate there is nothing to feed back: a stale gyro
  // sample read as the rate would drive a constant torque, and the vehicle
  // would spin up in open loop. The loop holds instead the torque it has
  // needed lately (the trim against the vehicle's own torque bias: centre of
  // mass, rotor spread), so the vehicle coasts near its rate.
  Eigen::Vector3d torque = trim_torque_;
  if (rates_measured) {
    torque = rate_.update(rate_sp_.w_B, w_B);
    const double dt = last_rate_t_ ? (t - *last_rate_t_).seconds() : 0.0;
    const double alpha = dt / (p_.trim_torque_time_s + dt);
    trim_torque_ += alpha * (torque - trim_torque_);
  }
  last_rate_t_ = t;
  mix_ = mixer_.mix(rate_sp_.thrust_mps2 * p_.plant.mass_kg, torque);
  cmd.rotor_speed_radps = mix_.rotor_speed_radps;
  return cmd;
}

void FlightController::engage_emergency_landing(Timestamp t, const msgs::StateEstimate& last_valid,
                                                double ground_z_m) {
  const double yaw = geometry::yaw_of(last_valid.q_WB);
  emergency_.engage(t, hover_.estimate(), last_valid.p_WB.z() - ground_z_m, yaw);
}

}  // namespace aerie::control
