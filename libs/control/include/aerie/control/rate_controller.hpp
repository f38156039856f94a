#pragma once
/// Body-rate control (paper §6): the feedback-linearising controller of
/// Faessler, Falanga & Scaramuzza ("Thrust mixing, saturation, and body-rate
/// control for accurate aggressive quadrotor flight", RA-L 2017):
///   tau = J K (w_ref - w) + w x J w,
/// which cancels the gyroscopic coupling and leaves each axis a first-order
/// loop with bandwidth K (before the rotors' own lag).

#include <Eigen/Core>

#include "aerie/control/control_params.hpp"

namespace aerie::control {

class RateController {
 public:
  explicit RateController(const ControlParams& p) : p_(p) {}

  /// Body torque [N m] for a rate reference and the measured rate [rad/s].
  [[nodiscard]] Eigen::Vector3d update(const Eigen::Vector3d& w_ref_B,
                                       const Eigen::Vector3d& w_B) const {
    const Eigen::Vector3d& J = p_.plant.inertia_kgm2;
    return J.cwiseProduct(p_.rate_gain.cwiseProduct(w_ref_B - w_B)) + w_B.cross(J.cwiseProduct(w_B));
  }

 private:
  ControlParams p_;
};

}  // namespace aerie::control
