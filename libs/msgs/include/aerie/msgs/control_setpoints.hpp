#pragma once
/// Set-points passed down the control cascade (paper §6): translation ->
/// attitude -> body rates -> mixer.

#include <Eigen/Geometry>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

/// What the attitude controller tracks: a thrust vector and a heading.
struct AttitudeSetpoint {
  Timestamp t;
  /// Mass-normalised thrust vector a_ref + g e_z in W (its direction is the
  /// desired body z axis) [m/s^2].
  Eigen::Vector3d thrust_W = Eigen::Vector3d(0, 0, 9.80665);
  double yaw = 0.0;                                  ///< [rad]
  Eigen::Vector3d w_ff_B = Eigen::Vector3d::Zero();  ///< feed-forward body rates [rad/s]
};

/// What the body-rate controller tracks.
struct RateSetpoint {
  Timestamp t;
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  ///< [rad/s]
  double thrust_mps2 = 0.0;                       ///< mass-normalised collective thrust
};

}  // namespace aerie::msgs
