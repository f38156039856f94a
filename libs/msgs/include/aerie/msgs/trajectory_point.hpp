#pragma once
/// The reference the guidance subsystem hands to control (paper §6): position
/// and its derivatives up to snap, yaw and yaw rate, all in the world frame W
/// (ENU) for the body frame B.

#include <Eigen/Core>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

struct TrajectoryPoint {
  Timestamp t;                                     ///< time the reference is for
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  ///< position [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  ///< velocity [m/s]
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();  ///< acceleration [m/s^2]
  Eigen::Vector3d j_WB = Eigen::Vector3d::Zero();  ///< jerk [m/s^3]
  Eigen::Vector3d s_WB = Eigen::Vector3d::Zero();  ///< snap [m/s^4]
  double yaw = 0.0;        ///< heading of x_B from x_W about z_W [rad], in (-pi, pi]
  double yaw_rate = 0.0;   ///< [rad/s]
  double yaw_accel = 0.0;  ///< [rad/s^2]

  /// The reference carried `dt` seconds ahead by its Taylor series (to snap,
  /// yaw to second order): how a faster loop uses a reference published at a
  /// lower rate.
  [[nodiscard]] TrajectoryPoint extrapolated(double dt) const {
    TrajectoryPoint r = *this;
    const double dt2 = dt * dt / 2.0, dt3 = dt2 * dt / 3.0, dt4 = dt3 * dt / 4.0;
    r.p_WB = p_WB + v_WB * dt + a_WB * dt2 + j_WB * dt3 + s_WB * dt4;
    r.v_WB = v_WB + a_WB * dt + j_WB * dt2 + s_WB * dt3;
    r.a_WB = a_WB + j_WB * dt + s_WB * dt2;
    r.j_WB = j_WB + s_WB * dt;
    r.yaw = yaw + yaw_rate * dt + yaw_accel * dt2;
    r.yaw_rate = yaw_rate + yaw_accel * dt;
    r.t = t + Duration::seconds(dt);
    return r;
  }
};

}  // namespace aerie::msgs
