#include "aerie/control/attitude_controller.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/geometry/rotation.hpp"

namespace aerie::control {

using Eigen::Quaterniond;
using Eigen::Vector3d;

AttitudeController::AttitudeController(const ControlParams& p) : p_(p) {}

Quaterniond AttitudeController::desired_attitude(const msgs::AttitudeSetpoint& sp) {
  const double n = sp.thrust_W.norm();
  const Vector3d z = n > 1e-9 ? Vector3d(sp.thrust_W / n) : Vector3d::UnitZ();
  return Quaterniond(geometry::attitude_from_z_and_yaw(z, sp.yaw)).normalized();
}

msgs::RateSetpoint AttitudeController::update(const msgs::AttitudeSetpoint& sp,
                                              const Quaterniond& q_WB) const {
  const Quaterniond q_des = desired_attitude(sp);
  const Quaterniond q_e = (q_WB.conjugate() * q_des).normalized();
  const double w = q_e.w(), x = q_e.x(), y = q_e.y(), z = q_e.z();
  const double n = std::sqrt(w * w + z * z);
  const double sgn = w >= 0.0 ? 1.0 : -1.0;
  Vector3d rate = Vector3d::Zero();
  if (n > 1e-9) {
    // q_red = (w^2 + z^2, w x - y z, w y + x z, 0) / n ; q_yaw = (w, 0, 0, z) / n
    const double red_x = (w * x - y * z) / n;
    const double red_y = (w * y + x * z) / n;
    const double yaw_z = z / n;
    rate.x() = 2.0 * p_.attitude_gain * sgn * red_x;
    rate.y() = 2.0 * p_.attitude_gain * sgn * red_y;
    rate.z() = 2.0 * p_.yaw_gain * sgn * yaw_z;
  } else {
    // Upside down relative to the set-point: tilt about body x first.
    rate.x() = p_.max_rate_radps;
  }
  // Feed-forward rates are expressed in the desired body frame.
  rate += q_e * sp.w_ff_B;
  for (int k = 0; k < 3; ++k) rate[k] = std::clamp(rate[k], -p_.max_rate_radps, p_.max_rate_radps);

  msgs::RateSetpoint out;
  out.t = sp.t;
  out.w_B = rate;
  out.thrust_mps2 = std::max(0.0, sp.thrust_W.dot(q_WB * Vector3d::UnitZ()));
  return out;
}

}  // namespace aerie::control
