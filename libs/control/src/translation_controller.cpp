#include "aerie/control/translation_controller.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::control {

using Eigen::Vector3d;

namespace {
// -3 dB frequency of (w/(s+w))^3 relative to w: sqrt(2^(1/3) - 1).
const double kTriplePoleBandwidth = std::sqrt(std::cbrt(2.0) - 1.0);
}  // namespace

TranslationController::TranslationController(const ControlParams& p) : p_(p) {
  const double w = p.translation_feedback_radps;
  kd_ = 3.0 * w;
  kp_ = 3.0 * w * w;
  ki_ = w * w * w;
  const double wf = p.translation_bandwidth_radps / kTriplePoleBandwidth;
  k1_ = 3.0 * wf;
  k2_ = 3.0 * wf * wf;
  k3_ = wf * wf * wf;
}

void TranslationController::reset(const msgs::StateEstimate& s) {
  p_f_ = s.p_WB;
  v_f_ = s.v_WB;
  a_f_.setZero();
  last_ref_.reset();
  integral_.setZero();
  saturated_ = false;
  initialised_ = true;
}

void TranslationController::propagate_prefilter(const msgs::TrajectoryPoint& ref, double dt) {
  // The error e = ref - f of the reference model obeys the homogeneous
  // e''' = -k1 e'' - k2 e' - k3 e whatever the reference does, so it is
  // propagated exactly with Phi = exp(A dt). The reference itself is carried
  // over the step by its Taylor series (to snap), so a smooth reference passes
  // without discretisation lag, and a jump between two references shows up as
  // an error that the filter then smooths.
  if (dt != phi_dt_) {
    Eigen::Matrix3d A;
    A << 0, 1, 0, 0, 0, 1, -k3_, -k2_, -k1_;
    // exp(A dt) by its Taylor series (|A dt| is small at controller rates).
    Eigen::Matrix3d term = Eigen::Matrix3d::Identity();
    phi_ = Eigen::Matrix3d::Identity();
    for (int n = 1; n < 20; ++n) {
      term = term * A * (dt / n);
      phi_ += term;
    }
    phi_dt_ = dt;
  }
  if (!last_ref_) {  // first step: the filter was just reset at this instant
    last_ref_ = ref;
    return;
  }
  const msgs::TrajectoryPoint& r0 = *last_ref_;
  const msgs::TrajectoryPoint pred = r0.extrapolated(dt);
  for (int k = 0; k < 3; ++k) {
    const Vector3d e(r0.p_WB[k] - p_f_[k], r0.v_WB[k] - v_f_[k], r0.a_WB[k] - a_f_[k]);
    const Vector3d e1 = phi_ * e;
    p_f_[k] = pred.p_WB[k] - e1[0];
    v_f_[k] = pred.v_WB[k] - e1[1];
    a_f_[k] = pred.a_WB[k] - e1[2];
  }
  last_ref_ = ref;
}

Vector3d TranslationController::limit(const Vector3d& thrust_W, bool* saturated) const {
  const double g = p_.gravity_mps2;
  Vector3d t = thrust_W;
  bool sat = false;
  const double z_lo = std::max(0.1 * g, g - p_.max_vertical_accel_mps2);
  const double z_hi = g + p_.max_vertical_accel_mps2;
  if (t.z() < z_lo || t.z() > z_hi) {
    t.z() = std::clamp(t.z(), z_lo, z_hi);
    sat = true;
  }
  const double h = t.head<2>().norm();
  const double h_max = t.z() * std::tan(p_.tilt_max_rad);
  if (h > h_max) {
    t.head<2>() *= h_max / h;
    sat = true;
  }
  if (saturated != nullptr) *saturated = sat;
  return t;
}

msgs::AttitudeSetpoint TranslationController::update(const msgs::TrajectoryPoint& ref,
                                                     const msgs::StateEstimate& s, double dt) {
  if (!initialised_) reset(s);
  propagate_prefilter(ref, dt);

  const Vector3d e_p = p_f_ - s.p_WB;
  const Vector3d e_v = v_f_ - s.v_WB;
  const Vector3d a_cmd = a_f_ + kp_ * e_p + kd_ * e_v + ki_ * integral_;
  bool sat = false;
  const Vector3d thrust = limit(a_cmd + Vector3d(0, 0, p_.gravity_mps2), &sat);
  saturated_ = sat;
  // Anti-windup: integrate only while the output is not saturated, and clamp.
  if (!sat) {
    integral_ += e_p * dt;
    const double i_max = p_.integral_limit_mps2 / ki_;
    for (int k = 0; k < 3; ++k) integral_[k] = std::clamp(integral_[k], -i_max, i_max);
  }
  msgs::AttitudeSetpoint sp;
  sp.t = s.t;
  sp.thrust_W = thrust;
  sp.yaw = ref.yaw;
  return sp;
}

}  // namespace aerie::control
