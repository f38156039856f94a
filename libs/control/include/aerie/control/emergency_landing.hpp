#pragma once
/// The emergency landing controller (paper §6): when the state estimate is
/// declared lost it overrides the translation controller and lands in open
/// loop, as in Mueller & D'Andrea 2012 and Lupashin et al. 2014: level
/// attitude at the current heading, and a thrust profile built from the last
/// known hover thrust:
///   1. thrust (1 - drop) x hover until the vehicle has accelerated to the
///      descent speed (t = v / (drop g));
///   2. hover thrust plus the model's drag at the descent speed, so the
///      descent continues at -2 m/s;
///   3. motors off at touchdown, seen by the accelerometer as an impact (the
///      vertical specific force spikes), or once the vehicle must have landed
///      (last known height / descent speed, plus a margin).
/// It needs only the IMU (attitude from the inner loops' own estimate).

#include <optional>

#include "aerie/control/control_params.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/msgs/control_setpoints.hpp"

namespace aerie::control {

class EmergencyLandingController {
 public:
  explicit EmergencyLandingController(const ControlParams& p) : p_(p) {}

  /// Takes over at `t` with the last hover thrust (mass-normalised), the last
  /// known height above the ground and heading.
  void engage(Timestamp t, double hover_thrust_mps2, double height_m, double yaw);
  [[nodiscard]] bool engaged() const { return engaged_at_.has_value(); }

  /// The attitude set-point at `t`; `f_z_B` is the latest vertical specific
  /// force from the accelerometer [m/s^2].
  [[nodiscard]] msgs::AttitudeSetpoint update(Timestamp t, double f_z_B);

  /// True once touchdown has been detected: the motors must be off.
  [[nodiscard]] bool touched_down() const { return touched_down_; }

 private:
  ControlParams p_;
  std::optional<Timestamp> engaged_at_;
  double hover_ = 9.80665;
  double height_ = 0.0;
  double yaw_ = 0.0;
  bool touched_down_ = false;
};

/// Learns the mass-normalised collective thrust that holds the vehicle in
/// hover from the thrust commanded in steady flight (a slow low-pass of the
/// vertical component of the commanded thrust, corrected by the commanded
/// vertical acceleration).
class HoverThrustEstimator {
 public:
  explicit HoverThrustEstimator(double gravity, double time_constant_s = 5.0)
      : estimate_(gravity), tau_(time_constant_s) {}
  void update(const Eigen::Vector3d& thrust_W, double a_ref_z, double dt);
  [[nodiscard]] double estimate() const { return estimate_; }

 private:
  double estimate_;
  double tau_;
};

}  // namespace aerie::control
