#pragma once
/// The vehicle state the controllers and the autonomy engine use, whatever
/// produced it (the simulator's truth before the EKF existed, the EKF now).

#include <Eigen/Geometry>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

struct StateEstimate {
  Timestamp t;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();  ///< body rates (bias-corrected gyro) [rad/s]
  /// false while the gyro measures nothing (its samples stopped or repeat):
  /// w_WB_B is then zero, not a stale sample, and the body-rate loop must
  /// not feed it back.
  bool rates_measured = true;
  bool valid = false;  ///< false: the estimate is lost (emergency landing controller takes over)
};

}  // namespace aerie::msgs
