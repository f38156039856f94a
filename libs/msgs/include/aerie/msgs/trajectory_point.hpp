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
};

}  // namespace aerie::msgs
