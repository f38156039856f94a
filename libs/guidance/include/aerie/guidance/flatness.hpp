#pragma once
/// Differential flatness of the quadrotor (Mellinger & Kumar, "Minimum snap
/// trajectory generation and control for quadrotors", ICRA 2011): position and
/// yaw with their derivatives determine attitude, collective thrust and body
/// rates. Paper §6: the guidance supplies these as feed-forward.

#include <Eigen/Geometry>

#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::guidance {

struct FlatState {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< reference attitude
  double thrust_mps2 = 0.0;  ///< collective thrust per unit mass along z_B [m/s^2]
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();  ///< body rates [rad/s]
};

/// The flat-output-to-state map. Body z is along a + g e_z; body x is chosen
/// orthogonal to y_C = (-sin yaw, cos yaw, 0), so that `yaw` is exactly the
/// Z-Y-X yaw of the attitude (`geometry::yaw_of`), the convention the rest of
/// aerie uses. The body rates are the exact derivative of this construction
/// (R^T dR/dt), not the small-tilt approximation w_z = yaw_rate z_W . z_B.
[[nodiscard]] FlatState flat_state(const msgs::TrajectoryPoint& ref, double gravity_mps2);

}  // namespace aerie::guidance
