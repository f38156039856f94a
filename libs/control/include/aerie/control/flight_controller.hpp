#pragma once
/// The cascade of paper §6 in one object, stepped by the runtime at three
/// rates: translation (thrust vector), attitude (body-rate reference and
/// collective thrust), body rates + mixer (rotor speed commands). The
/// emergency landing controller replaces the translation loop once engaged.
/// Time and dt are arguments; nothing here reads a clock.

#include <optional>

#include "aerie/control/attitude_controller.hpp"
#include "aerie/control/emergency_landing.hpp"
#include "aerie/control/mixer.hpp"
#include "aerie/control/rate_controller.hpp"
#include "aerie/control/translation_controller.hpp"
#include "aerie/msgs/motor_command.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::control {

class FlightController {
 public:
  explicit FlightController(const ControlParams& p);

  /// Motors on at the idle speed, loops inactive (on the ground before a
  /// takeoff: no thrust that wind could turn into a slide).
  void arm_idle();
  /// Motors on with the loops running, reset to `s`.
  void arm(const msgs::StateEstimate& s);
  void disarm();
  [[nodiscard]] bool armed() const { return armed_; }
  [[nodiscard]] bool idle() const { return idle_; }

  /// Translation loop: the reference and its feed-forward body rates.
  void translation_step(const msgs::TrajectoryPoint& ref, const Eigen::Vector3d& w_ff_B,
                        const msgs::StateEstimate& s, double dt);
  /// Attitude loop; `f_z_B` (latest accelerometer z) serves touchdown detection
  /// of the emergency landing controller.
  void attitude_step(Timestamp t, const Eigen::Quaterniond& q_WB, double f_z_B);
  /// Body-rate loop and mixer: the motor command. While `rates_measured` is
  /// false (the gyro failed) nothing is fed back: the loop holds the torque
  /// it has needed lately (its output low-passed over trim_torque_time_s).
  [[nodiscard]] msgs::MotorCommand rate_step(Timestamp t, const Eigen::Vector3d& w_B,
                                             bool rates_measured);

  /// Hands control to the emergency landing controller (state estimate lost).
  void engage_emergency_landing(Timestamp t, const msgs::StateEstimate& last_valid,
                                double ground_z_m);
  [[nodiscard]] bool emergency() const { return emergency_.engaged(); }

  [[nodiscard]] const msgs::AttitudeSetpoint& attitude_setpoint() const { return att_sp_; }
  [[nodiscard]] const msgs::RateSetpoint& rate_setpoint() const { return rate_sp_; }
  [[nodiscard]] const MixerResult& last_mix() const { return mix_; }
  [[nodiscard]] double hover_thrust() const { return hover_.estimate(); }
  [[nodiscard]] const TranslationController& translation() const { return translation_; }
  [[nodiscard]] const ControlParams& params() const { return p_; }

 private:
  ControlParams p_;
  TranslationController translation_;
  AttitudeController attitude_;
  RateController rate_;
  Mixer mixer_;
  EmergencyLandingController emergency_;
  HoverThrustEstimator hover_;
  msgs::AttitudeSetpoint att_sp_;
  msgs::RateSetpoint rate_sp_;
  MixerResult mix_;
  Eigen::Vector3d trim_torque_ = Eigen::Vector3d::Zero();  // low-passed rate-loop torque [N m]
  std::optional<Timestamp> last_rate_t_;
  bool armed_ = false;
  bool idle_ = false;
};

}  // namespace aerie::control
