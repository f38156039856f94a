#pragma once
/// Is the accelerometer still telling the truth? A shock can step an
/// accelerometer's bias far beyond the random walk the filter models (0.5
/// m/s^2 where the model allows millimetres per second squared in a second).
/// The filter then trusts its integration, its covariance stays small, and
/// each height measurement moves the estimate only a little: the estimate
/// holds its height while the vehicle sinks, and soon the gates reject the
/// measurements that would have said so.
///
/// The signature is that independent height sources agree against the
/// filter: their innovations keep one sign. As PX4's EKF2 does with its
/// "bad vertical accelerometer" test, this monitor watches for it -- here, the
/// vertical innovation over its predicted standard deviation, low-passed per
/// source (GPS, barometer, a landmark such as the pad) over `time_s`. When two
/// sources seen within the last 2 `time_s` both exceed `ratio` with the same
/// sign, the accelerometer is declared inconsistent, and stays so for
/// `probation_s` after the test last tripped. When it trips, the estimator
/// opens the covariance of the velocity, position and accelerometer bias for
/// what a step of `bias_step_mps2` has done meanwhile, and propagates with the
/// larger accelerometer noise and bias walk below, so the measurements lead
/// and the bias is learned in seconds. One source alone
/// never trips it: a GPS jump or a drifting barometer disagrees with the
/// others, not with them.
///
/// Pure: time is an argument.

#include <array>

#include "aerie/core/timestamp.hpp"

namespace aerie::estimation {

struct AccelConsistencyParams {
  friend bool operator==(const AccelConsistencyParams&, const AccelConsistencyParams&) = default;
  double ratio = 2.0;            ///< low-passed innovation / sigma that counts as a disagreement
  double time_s = 0.5;           ///< time constant of the low-pass [s]
  double probation_s = 10.0;     ///< inflated process noise this long after the last trip [s]
  double accel_noise = 0.5;      ///< while inconsistent [m/s^2/sqrt(Hz)]
  double accel_bias_walk = 0.2;  ///< while inconsistent [m/s^3/sqrt(Hz)]
  /// The bias step the covariance is opened for when the test trips [m/s^2].
  double bias_step_mps2 = 1.0;
};

enum class HeightSource { kGps, kBaro, kLandmark };

class AccelConsistency {
 public:
  explicit AccelConsistency(const AccelConsistencyParams& p) : p_(p) {}

  /// A vertical innovation of `source` at `t`, over its predicted standard
  /// deviation (gated or not). Non-finite values are ignored.
  void add(HeightSource source, Timestamp t, double ratio);
  /// True from a trip until probation_s after the last one.
  [[nodiscard]] bool inconsistent(Timestamp now) const;
  /// The low-passed ratio of a source (0 before its first sample).
  [[nodiscard]] double mean_ratio(HeightSource source) const;
  void reset();

 private:
  struct Channel {
    double mean = 0.0;
    Timestamp last;
    bool seen = false;
  };
  AccelConsistencyParams p_;
  std::array<Channel, 3> channels_{};
  Timestamp tripped_at_;
  bool tripped_ = false;
};

}  // namespace aerie::estimation
