#include "aerie/control/mixer.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <limits>

namespace aerie::control {

using Eigen::Vector4d;

Mixer::Mixer(const ControlParams& p) : p_(p) {
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d& r = p.plant.rotor_p_B[i];
    // Thrust along +z_B at r: torque r x (0, 0, T) = (r_y T, -r_x T, 0); drag
    // torque -spin k_m T about z_B.
    allocation_.col(i) =
        Vector4d(1.0, r.y(), -r.x(), -p.plant.rotor_spin[i] * p.plant.moment_coefficient_m);
  }
  inverse_ = allocation_.inverse();
  // The saturation scheme shifts the collective by equal per-rotor thrust
  // changes; that needs a layout whose collective maps to equal thrusts.
  const Vector4d per_collective = inverse_ * Vector4d(1.0, 0.0, 0.0, 0.0);
  symmetric_ = (per_collective.array() - 0.25).abs().maxCoeff() < 1e-9;
  t_min_ = p.rotor_thrust(p.min_rotor_speed_radps);
  t_max_ = p.rotor_thrust(p.max_rotor_speed_radps);
}

Vector4d Mixer::wrench(const Vector4d& thrusts) const {
  return allocation_ * thrusts;
}

MixerResult Mixer::mix(double collective_n, const Eigen::Vector3d& torque_nm) const {
  MixerResult out;
  Vector4d base = inverse_ * Vector4d(collective_n, torque_nm.x(), torque_nm.y(), 0.0);
  const Vector4d yaw = inverse_ * Vector4d(0.0, 0.0, 0.0, torque_nm.z());

  // 1. Roll and pitch first, then collective. For the symmetric layouts the
  // mixer accepts, an equal change of every rotor's thrust changes only the
  // collective.
  const double lo = base.minCoeff(), hi = base.maxCoeff();
  const double range = t_max_ - t_min_;
  if (hi - lo > range) {
    // Even with all the collective freedom roll/pitch do not fit: scale them.
    base.array() -= base.mean();
    base *= range / (hi - lo);
    base.array() += t_min_ - base.minCoeff();
    out.saturated = true;
  } else if (lo < t_min_) {
    base.array() += t_min_ - lo;
    out.saturated = true;
  } else if (hi > t_max_) {
    base.array() -= hi - t_max_;
    out.saturated = true;
  }
  // 2. The largest fraction of yaw that still fits.
  double lambda = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (yaw[i] > 0.0) lambda = std::min(lambda, (t_max_ - base[i]) / yaw[i]);
    if (yaw[i] < 0.0) lambda = std::min(lambda, (t_min_ - base[i]) / yaw[i]);
  }
  lambda = std::clamp(lambda, 0.0, 1.0);
  if (lambda < 1.0) out.saturated = true;
  Vector4d thrusts = base + lambda * yaw;
  for (int i = 0; i < 4; ++i) thrusts[i] = std::clamp(thrusts[i], t_min_, t_max_);

  const Vector4d w = wrench(thrusts);
  out.collective_n = w[0];
  out.torque_nm = w.tail<3>();
  for (int i = 0; i < 4; ++i) {
    out.thrust_n[i] = thrusts[i];
    out.rotor_speed_radps[i] = p_.rotor_speed_for(thrusts[i]);
  }
  return out;
}

}  // namespace aerie::control
