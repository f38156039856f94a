#pragma once

#include <Eigen/Core>

namespace aerie::msgs {

/// The landing vision's estimate of the pad (vision::PadFilter::estimate),
/// as the landing autopilot reads it.
struct PadEstimate {
  bool initialised = false;                        ///< at least one measurement
  bool converged = false;                          ///< within the filter's convergence thresholds
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();  ///< the landing point in W [m]
  double yaw = 0.0;                                ///< P's yaw in W [rad]
};

}  // namespace aerie::msgs
