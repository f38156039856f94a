#pragma once
/// How much is the IMU shaking? The filter's process noise is the sensor's
/// datasheet density, measured at rest. A loose mount or an unbalanced
/// propeller adds vibration far above it (1 m/s^2 rms against the
/// accelerometer's 0.06): the filter, propagating with the datasheet's
/// noise, believes an estimate that wanders by decimetres to within
/// centimetres, and its gates then reject the pad's fixes that would pull it
/// back (docs/estimation.md). PX4's EKF2 and ArduPilot's EKF3 both watch the
/// vibration for the same reason.
///
/// The monitor measures the noise from the samples themselves: the
/// difference of consecutive samples is the sum of two independent noise
/// draws (the vehicle's own motion changes little in one IMU period), so
/// half its mean square, low-passed over `time_s`, is the per-sample
/// variance, and variance x period the noise density the filter uses. When
/// that density exceeds the model's by `ratio`, the estimator propagates
/// with the measured one instead.
///
/// A shock is not vibration: a touchdown's impact, or a bias that steps,
/// is one large difference, and a plain mean square would read it as noise
/// for seconds after (15 times the datasheet's at a touchdown, which then
/// let a filter that had missed the touchdown diverge). Each squared
/// difference counts for at most `clip` times the running mean, so one
/// sample moves the estimate by little while vibration that stays builds it
/// up within about a second. Until `time_s` of samples is seen (at rest on
/// the pad, where the estimator initialises) nothing is clipped.
///
/// Pure: the sample period is an argument.

#include <Eigen/Core>
#include <optional>

namespace aerie::estimation {

struct VibrationParams {
  friend bool operator==(const VibrationParams&, const VibrationParams&) = default;
  double time_s = 1.0;  ///< time constant of the low-pass of the squared differences [s]
  double ratio = 3.0;   ///< measured density over the model's that counts as vibration
  double clip = 9.0;    ///< one squared difference counts for at most this x the mean
};

class VibrationMonitor {
 public:
  explicit VibrationMonitor(const VibrationParams& p) : p_(p) {}

  /// One IMU sample (specific force [m/s^2], rate [rad/s]), `dt_s` after the last.
  void add(const Eigen::Vector3d& f_B, const Eigen::Vector3d& w_B, double dt_s);
  /// Measured noise densities, per axis averaged [m/s^2/sqrt(Hz)], [rad/s/sqrt(Hz)];
  /// 0 until `time_s` of samples has been seen.
  [[nodiscard]] double accel_density() const;
  [[nodiscard]] double gyro_density() const;
  /// The density to propagate with: the measured one when it exceeds
  /// `ratio` x `model`, else `model`.
  [[nodiscard]] double choose(double model, double measured) const;
  void reset();

 private:
  VibrationParams p_;
  std::optional<Eigen::Vector3d> last_f_, last_w_;
  double accel_ms_ = 0.0, gyro_ms_ = 0.0;  // low-passed mean square of a difference, per axis
  double period_s_ = 0.0;                  // low-passed sample period
  double seen_s_ = 0.0;
};

}  // namespace aerie::estimation
