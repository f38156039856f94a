#pragma once

namespace aerie::msgs {

/// What the state estimator says of itself (estimation::Estimator::health):
/// the engine's health monitor and preflight checks read it.
struct EstimatorHealth {
  bool initialised = false;
  bool valid = false;  ///< usable for control; false -> emergency landing controller
  bool imu_timeout = false, imu_stuck = false;
  /// The height sources agree against the accelerometer (estimation's
  /// accel_consistency.hpp): the filter runs on inflated accelerometer noise
  /// meanwhile.
  bool accel_inconsistent = false;
  bool gps_timeout = false, gps_lost = false;
  bool gps_inconsistent = false;  ///< fixes arrive but the gate has rejected them for gps_timeout_s
  bool baro_timeout = false, mag_timeout = false, mag_disturbed = false;
  bool diverged = false, uncertain = false;
  int gps_rejected = 0, gps_velocity_rejected = 0, baro_rejected = 0, mag_rejected = 0;
  int position_rejected = 0;  ///< landmark (pad) position fixes
  int gps_resets = 0;         ///< resets to the receiver after a run of rejected fixes
  int landmark_resets = 0;    ///< resets to the pad after a run of rejected pad fixes
  double position_sigma_m = 0.0;
  double gps_nis_mean = 0.0;
};

}  // namespace aerie::msgs
