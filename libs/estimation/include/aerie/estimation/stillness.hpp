#pragma once
/// Is the vehicle at rest? The test the estimator's ground initialisation
/// runs over its still period, driven by the IMU's noise model rather than by
/// the largest single sample (which grows with the window's length and with
/// the noise draw, and so fails at random on a vehicle that is at rest).
///
/// Per sensor (gyro, accelerometer), the sample variance over the window,
/// summed over the three axes, is compared with what a resting vehicle gives:
/// white noise of the data-sheet density at the window's sample rate, up to
/// `noise_margin` times it, plus a small motion the initialisation tolerates
/// (a vehicle rocked on its feet by the wind). Under that hypothesis
/// (N-1) s^2 / sigma^2 summed over the axes is chi-square with 3(N-1) degrees
/// of freedom; the window is rejected above its (1 - false_alarm) quantile, so
/// the chance of rejecting a vehicle at rest is `false_alarm` whatever the
/// window's length.
///
/// The mean specific force must be gravity to within `gravity_sigmas` times
/// the accelerometer's turn-on bias (the bias the filter then estimates): a
/// fixed tolerance (it was 0.5 m/s^2, 2.6 sigma of this IMU's bias) grounds a
/// healthy vehicle whose bias happens to be large.

#include <Eigen/Core>
#include <span>
#include <string>

#include "aerie/msgs/sensors.hpp"

namespace aerie::estimation {

struct StillnessParams {
  friend bool operator==(const StillnessParams&, const StillnessParams&) = default;
  double gyro_noise_density = 3.4e-4;  ///< rad/s/sqrt(Hz), the data sheet's
  double accel_noise_density = 4e-3;   ///< m/s^2/sqrt(Hz)
  double accel_bias_sigma = 0.2;       ///< turn-on bias, 1 sigma per axis [m/s^2]
  double gravity_mps2 = 9.80665;
  double noise_margin = 3.0;  ///< a sensor this much noisier than its data sheet is still at rest
  double gyro_motion_rms_radps = 0.01;  ///< rocking tolerated, per axis
  double accel_motion_rms_mps2 = 0.1;
  double gravity_sigmas = 5.0;
  double false_alarm = 1e-6;  ///< chance of rejecting a resting vehicle
};

enum class StillVerdict { kStill, kTooFewSamples, kRotating, kAccelerating, kNotGravity };

struct StillnessResult {
  StillVerdict verdict = StillVerdict::kTooFewSamples;
  double gyro_rms_radps = 0.0;                            ///< per axis, about the mean
  double accel_rms_mps2 = 0.0;                            ///< per axis, about the mean
  double gyro_limit_radps = 0.0, accel_limit_mps2 = 0.0;  ///< what the test allowed
  double gravity_error_mps2 = 0.0;                        ///< |mean f| - g
  Eigen::Vector3d mean_w_B = Eigen::Vector3d::Zero(), mean_f_B = Eigen::Vector3d::Zero();
  [[nodiscard]] bool still() const { return verdict == StillVerdict::kStill; }
};

[[nodiscard]] std::string to_string(StillVerdict v);

/// The upper (1 - alpha) quantile of the chi-square distribution with `dof`
/// degrees of freedom (Wilson-Hilferty's cube-root normal approximation,
/// within 0.1 % for dof >= 30; exact enough for a detection threshold).
[[nodiscard]] double chi_square_quantile(double dof, double alpha);

/// The test over a window of IMU samples (in time order, at least 10).
[[nodiscard]] StillnessResult test_stillness(std::span<const msgs::ImuSample> window,
                                             const StillnessParams& p);

}  // namespace aerie::estimation
