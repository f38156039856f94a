#include "aerie/control/emergency_landing.hpp"

#include <cmath>

namespace aerie::control {

void EmergencyLandingController::engage(Timestamp t, double hover_thrust_mps2, double height_m,
                                        double yaw) {
  if (engaged_at_) return;
  engaged_at_ = t;
  hover_ = hover_thrust_mps2;
  height_ = std::max(0.0, height_m);
  yaw_ = yaw;
  touched_down_ = false;
}

msgs::AttitudeSetpoint EmergencyLandingController::update(Timestamp t, double f_z_B) {
  msgs::AttitudeSetpoint sp;
  sp.t = t;
  sp.yaw = yaw_;
  if (!engaged_at_ || touched_down_) {
    sp.thrust_W.setZero();
    return sp;
  }
  const double elapsed = (t - *engaged_at_).seconds();
  const double v = p_.emergency_descent_mps;
  const double drop_accel = p_.emergency_drop_fraction * p_.gravity_mps2;
  const double t_drop = v / drop_accel;
  // Hover plus the body drag the model predicts at the descent speed.
  const double drag_k = 0.5 * p_.plant.air_density_kgpm3 * p_.plant.drag_area_m2.z();
  const double drag_mps2 = drag_k * v * v / p_.plant.mass_kg;
  double thrust = hover_ - drag_mps2;
  if (elapsed < t_drop) thrust = hover_ * (1.0 - p_.emergency_drop_fraction);
  // Time by which the vehicle must be down: the drop phase covers v t / 2.
  const double t_down = t_drop + std::max(0.0, height_ - 0.5 * v * t_drop) / v + 3.0;
  const bool impact = elapsed > 0.5 && f_z_B > p_.touchdown_specific_force_mps2;
  if (impact || elapsed > t_down) {
    touched_down_ = true;
    thrust = 0.0;
  }
  sp.thrust_W = Eigen::Vector3d(0.0, 0.0, thrust);
  return sp;
}

void HoverThrustEstimator::update(const Eigen::Vector3d& thrust_W, double a_ref_z, double dt) {
  const double sample = thrust_W.z() - a_ref_z;
  const double alpha = dt / (tau_ + dt);
  estimate_ += alpha * (sample - estimate_);
}

}  // namespace aerie::control
