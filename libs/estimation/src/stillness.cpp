#include "aerie/estimation/stillness.hpp"

#include <cmath>

namespace aerie::estimation {

using Eigen::Vector3d;

std::string to_string(StillVerdict v) {
  switch (v) {
    case StillVerdict::kStill:
      return "still";
    case StillVerdict::kTooFewSamples:
      return "too few samples";
    case StillVerdict::kRotating:
      return "rotating";
    case StillVerdict::kAccelerating:
      return "accelerating";
    case StillVerdict::kNotGravity:
      return "specific force is not gravity";
  }
  return "?";
}

namespace {

// z with P(Z > z) = alpha for a standard normal Z (bisection on erfc; the
// tail probability is monotonic, 60 halvings reach double precision).
double normal_upper_quantile(double alpha) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Sum over the axes of the squared deviations from the mean.
double scatter(std::span<const msgs::ImuSample> w, const Vector3d& mean,
               Vector3d msgs::ImuSample::*field) {
  double s = 0.0;
  for (const auto& x : w) s += (x.*field - mean).squaredNorm();
  return s;
}

}  // namespace

double chi_square_quantile(double dof, double alpha) {
  // Wilson & Hilferty (1931): (X/k)^(1/3) is nearly normal with mean
  // 1 - 2/(9k) and variance 2/(9k).
  const double z = normal_upper_quantile(alpha);
  const double c = 2.0 / (9.0 * dof);
  const double r = 1.0 - c + z * std::sqrt(c);
  return dof * r * r * r;
}

StillnessResult test_stillness(std::span<const msgs::ImuSample> window, const StillnessParams& p) {
  StillnessResult r;
  const size_t n = window.size();
  if (n < 10) return r;
  const double span_s = (window.back().t - window.front().t).seconds();
  if (span_s <= 0.0) return r;
  const double rate_hz = static_cast<double>(n - 1) / span_s;
  for (const auto& s : window) {
    r.mean_w_B += s.w_B;
    r.mean_f_B += s.f_B;
  }
  r.mean_w_B /= static_cast<double>(n);
  r.mean_f_B /= static_cast<double>(n);
  const double dof = 3.0 * static_cast<double>(n - 1);
  r.gyro_rms_radps = std::sqrt(scatter(window, r.mean_w_B, &msgs::ImuSample::w_B) / dof);
  r.accel_rms_mps2 = std::sqrt(scatter(window, r.mean_f_B, &msgs::ImuSample::f_B) / dof);
  // The largest per-axis standard deviation a resting vehicle reaches with
  // probability 1 - false_alarm: sigma * sqrt(q / dof).
  const double k = std::sqrt(chi_square_quantile(dof, p.false_alarm) / dof);
  const auto limit = [&](double density, double motion) {
    const double white = p.noise_margin * density * std::sqrt(rate_hz);
    return k * std::sqrt(white * white + motion * motion);
  };
  r.gyro_limit_radps = limit(p.gyro_noise_density, p.gyro_motion_rms_radps);
  r.accel_limit_mps2 = limit(p.accel_noise_density, p.accel_motion_rms_mps2);
  r.gravity_error_mps2 = r.mean_f_B.norm() - p.gravity_mps2;
  if (r.gyro_rms_radps > r.gyro_limit_radps) {
    r.verdict = StillVerdict::kRotating;
  } else if (r.accel_rms_mps2 > r.accel_limit_mps2) {
    r.verdict = StillVerdict::kAccelerating;
  } else if (std::abs(r.gravity_error_mps2) > p.gravity_sigmas * p.accel_bias_sigma) {
    r.verdict = StillVerdict::kNotGravity;
  } else {
    r.verdict = StillVerdict::kStill;
  }
  return r;
}

}  // namespace aerie::estimation
