#include "aerie/runtime/motor_control.hpp"

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/flatness.hpp"

namespace aerie::runtime {

MotorControl::MotorControl(const control::ControlParams& c, vehicle::Vehicle& vehicle,
                           Scheduler& scheduler, StateSource& state)
    : gravity_mps2_(c.gravity_mps2), io_(vehicle), state_source_(state), controller_(c) {
  translation_dt_ = Duration::period_of(c.translation_rate_hz);
  attitude_dt_ = Duration::period_of(c.attitude_rate_hz);
  const Timestamp start = scheduler.now();
  scheduler.add(
      "stack.translation", translation_dt_, [this](Timestamp t) { translation_tick(t); }, start);
  scheduler.add(
      "stack.attitude", attitude_dt_, [this](Timestamp t) { attitude_tick(t); }, start);
  scheduler.add(
      "stack.body_rate", Duration::period_of(c.body_rate_rate_hz),
      [this](Timestamp t) { rate_tick(t); }, start);
  state_ = state_source_.estimate(start);
  reference_.p_WB = state_.p_WB;
  reference_.yaw = geometry::yaw_of(state_.q_WB);
}

void MotorControl::arm(Timestamp t) {
  state_ = state_source_.estimate(t);
  controller_.arm(state_);
}

void MotorControl::disarm() {
  controller_.disarm();
  msgs::MotorCommand off;
  io_.command(off);
}

ControlStatus MotorControl::status() const {
  ControlStatus s;
  s.armed = controller_.armed();
  s.idle = controller_.idle();
  s.emergency = controller_.emergency();
  s.thrust_mps2 = controller_.rate_setpoint().thrust_mps2;
  s.hover_thrust_mps2 = controller_.hover_thrust();
  return s;
}

void MotorControl::follow(Timestamp, const msgs::TrajectoryPoint& reference) {
  reference_ = reference;
  w_ff_B_ = guidance::flat_state(reference_, gravity_mps2_).w_WB_B;
}

void MotorControl::translation_tick(Timestamp t) {
  state_ = state_source_.estimate(t);
  if (!controller_.armed()) return;
  // The 20 Hz reference carried to this instant by its own derivatives --
  // never beyond one guidance period: after the list is cleared the last
  // sample of a move stays (a new element planned from it continues
  // smoothly), and carried ahead by its velocity and acceleration without
  // end it ran away (a vehicle holding over the pad for its camera dived).
  const double ahead_s = std::min((t - reference_.t).seconds(), 1.0 / kGuidanceRateHz);
  const msgs::TrajectoryPoint ref = reference_.extrapolated(ahead_s);
  controller_.translation_step(ref, w_ff_B_, state_, translation_dt_.seconds());
}

void MotorControl::attitude_tick(Timestamp t) {
  const msgs::StateEstimate s = state_source_.estimate(t);
  controller_.attitude_step(t, s.q_WB, state_source_.latest_imu().f_B.z());
}

void MotorControl::rate_tick(Timestamp t) {
  if (!controller_.armed()) return;
  const msgs::StateEstimate s = state_source_.estimate(t);
  const msgs::MotorCommand cmd = controller_.rate_step(t, s.w_WB_B, s.rates_measured);
  io_.command(cmd);
}

}  // namespace aerie::runtime
