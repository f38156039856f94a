#pragma once
/// Attitude control (paper §6): the tilt-prioritised quaternion controller of
/// Brescianini, Hehn & D'Andrea ("Nonlinear quadrocopter attitude control",
/// ETH technical report, 2013), as used by Faessler et al. 2015.
///
/// The error q_e = q_WB^-1 q_des is split into a tilt part and a yaw part,
/// q_e = q_red (x) q_yaw, with q_yaw = (w, 0, 0, z)/sqrt(w^2 + z^2); the body
/// rate command is
///   w_cmd = (2/tau_rp) sgn(w) (q_red,x, q_red,y, 0) + (2/tau_y) sgn(w) (0, 0, q_yaw,z)
///           + q_e * w_ff,
/// so the thrust direction converges first and independently of the yaw, and
/// each small error decays with its time constant (1/bandwidth). The
/// collective thrust is the demanded thrust vector projected on the current
/// body z axis.

#include "aerie/control/control_params.hpp"
#include "aerie/msgs/control_setpoints.hpp"
#include "aerie/msgs/state_estimate.hpp"

namespace aerie::control {

class AttitudeController {
 public:
  explicit AttitudeController(const ControlParams& p);

  [[nodiscard]] msgs::RateSetpoint update(const msgs::AttitudeSetpoint& sp,
                                          const Eigen::Quaterniond& q_WB) const;

  /// The desired attitude of a set-point (Z-Y-X yaw, body z along the thrust).
  [[nodiscard]] static Eigen::Quaterniond desired_attitude(const msgs::AttitudeSetpoint& sp);

 private:
  ControlParams p_;
};

}  // namespace aerie::control
