#include "aerie/guidance/velocity_blend.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {
namespace {

// Integral of the smooth step S from 0 to s; I(1) = 1/2.
double smooth_step_integral(double s) {
  const double s2 = s * s;
  const double s5 = s2 * s2 * s;
  return s5 * (7.0 + s * (-14.0 + s * (10.0 - 2.5 * s)));
}

}  // namespace

double blend_min_duration(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                          const VehicleLimits& limits) {
  const Eigen::Vector3d dv = v2 - v1;
  const double dv_norm = dv.norm();
  if (dv_norm == 0.0) return 0.0;
  // |a| = |dv| S'/T and |j| = |dv| |S''| / T^2 peak at the factors above.
  const double t_accel = kBlendPeakAccelFactor * dv_norm / limits.max_accel_mps2;
  const double t_jerk = std::sqrt(kBlendPeakJerkFactor * dv_norm / limits.max_jerk_mps3);
  // Tilt: |a_h| <= tan(max) (g + a_z) along the whole blend; both sides are
  // linear in S'/T, so it suffices at the peak of S'.
  const double tan_max = std::tan(limits.max_tilt_rad);
  const double need = dv.head<2>().norm() - tan_max * dv.z();
  const double t_tilt =
      need > 0.0 ? kBlendPeakAccelFactor * need / (geometry::kGravity * tan_max) : 0.0;
  // A margin of 1e-9 keeps a plan made exactly at a limit inside it after rounding.
  return (1.0 + 1e-9) * std::max({t_accel, t_jerk, t_tilt});
}

double blend_nominal_duration(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                              const PlannerParams& planner) {
  const double dv = (v2 - v1).norm();
  return std::max(kBlendPeakAccelFactor * dv / planner.nominal_accel_mps2,
                  std::sqrt(kBlendPeakJerkFactor * dv / planner.nominal_jerk_mps3));
}

double blend_corner_offset_rate(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2) {
  // p(s) - w = T f(s) with f(s) = v1 (s - 1/2) + (v2 - v1) I(s); minimise |f|.
  const Eigen::Vector3d dv = v2 - v1;
  auto dist2 = [&](double s) {
    return (v1 * (s - 0.5) + dv * smooth_step_integral(s)).squaredNorm();
  };
  // The blend is a smooth arc, so its distance to the waypoint has one minimum
  // per bracket of this sampling; golden-section refinement then pins it down
  // (the distance is flat at its minimum, so 30 steps are ample).
  constexpr int kSamples = 32;
  int best = 0;
  double best_d2 = dist2(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double d2 = dist2(static_cast<double>(i) / kSamples);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  double lo = std::max(0.0, (best - 1.0) / kSamples);
  double hi = std::min(1.0, (best + 1.0) / kSamples);
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = dist2(x1), f2 = dist2(x2);
  for (int it = 0; it < 30; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = dist2(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = dist2(x2);
    }
  }
  return std::sqrt(std::min({best_d2, f1, f2}));
}

}  // namespace aerie::guidance
