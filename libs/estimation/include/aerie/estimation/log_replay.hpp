#pragma once
/// Replay of a real flight log (inertialnav_log.hpp) through the estimator,
/// compared with the onboard estimate the log holds, and with what is known
/// without it: zero velocity before takeoff, the log's own IMU in flight.

#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/estimation/inertialnav_log.hpp"
#include "aerie/estimation/mag_calibration.hpp"

namespace aerie::estimation {

/// How the replay runs. `declination_deg`, `inclination_deg` and
/// `ignore_delays` come from the command line (they belong to the log); the
/// rest from the replay's parameter file (ReplayProfile).
struct ReplayOptions {
  friend bool operator==(const ReplayOptions&, const ReplayOptions&) = default;
  double declination_deg = 8.5;  ///< site field (the f450 log: Colorado, NOAA WMM)
  double inclination_deg = 66.0;
  /// Fit the magnetometer's hard-iron offset to the log's own samples (a log
  /// whose autopilot applied no offsets needs it; see mag_calibration.hpp).
  bool fit_hard_iron = true;
  /// GPS rejected this long without a break: a glitch. The onboard reference
  /// is compared up to its start (an estimator that follows the glitch and one
  /// that rejects it cannot agree afterwards).
  double glitch_rejection_s = 1.0;
  /// Fuse every sample at its log time, as if it had no latency.
  bool ignore_delays = false;
  /// The vehicle is taken to sit still before takeoff until the IMU first
  /// turns faster than this or its specific force leaves the first second's
  /// magnitude by more than `rest_accel_mps2`; `rest_margin_s` before that
  /// moment the still period ends. There the true velocity is known: zero.
  double rest_gyro_radps = 0.1, rest_accel_mps2 = 0.5, rest_margin_s = 1.0;
  /// Window over which a vertical velocity's change is compared with the
  /// IMU's integral of vertical acceleration.
  double imu_consistency_window_s = 1.0;
};

/// The estimator's noise model for the class of sensors another vehicle
/// flew, in place of the parts of the vehicle file's that describe its own
/// sensors (the `noise` section of a replay parameter file).
struct ReplayNoise {
  friend bool operator==(const ReplayNoise&, const ReplayNoise&) = default;
  double gyro_noise = 5e-3, gyro_bias_walk = 1e-4;    ///< rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)
  double accel_noise = 0.05, accel_bias_walk = 1e-3;  ///< m/s^2/sqrt(Hz), m/s^3/sqrt(Hz)
  Eigen::Vector3d gps_antenna_B = Eigen::Vector3d::Zero();
  double gps_noise_h_m = 1.0, gps_noise_v_m = 2.0;
  double gps_velocity_noise_mps = 0.3, gps_velocity_noise_v_mps = 0.5;
  double mag_noise = 0.05;
  Eigen::Vector3d mag_hard_iron_ut = Eigen::Vector3d::Zero();
  double mag_disturbance_ratio = 0.5;
  /// `vehicle`'s estimator parameters with these in place of its sensors'.
  [[nodiscard]] EstimatorParams applied_to(EstimatorParams vehicle) const;
};

/// A replay parameter file (config/replay/inertialnav.yaml): its defaults
/// are that file's values.
struct ReplayProfile {
  friend bool operator==(const ReplayProfile&, const ReplayProfile&) = default;
  ReplayNoise noise;
  ReplayOptions options;
  [[nodiscard]] static Result<ReplayProfile> load(const std::string& path);
};

/// One IMU step of the replay: our estimate and, when the log has one close
/// in time, the onboard reference (its height datum aligned to ours).
struct ReplayTrackRow {
  double t_s = 0.0;          ///< log time
  Eigen::Vector3d p_W, v_W;  ///< ours, ENU at the first fix [m, m/s]
  Eigen::Quaterniond q_WB;   ///< ours
  double f_up_mps2 = 0.0;    ///< the IMU's specific force, upwards through q_WB
  std::optional<Eigen::Vector3d> p_ref_W, v_ref_W;
};

struct ReplayReport {
  double duration_s = 0.0;
  /// Versus the reference, up to the glitch (or the whole log without one).
  double pos_h_rms_m = 0.0, pos_v_rms_m = 0.0, vel_rms_mps = 0.0, vel_h_rms_mps = 0.0;
  double vel_v_rms_mps = 0.0;  ///< vertical velocity alone, up to the glitch
  /// Before takeoff, where the truth is zero velocity: the still period
  /// compared (log time, from our initialisation), our speed's RMS and the
  /// reference's. 0 s when the log starts in flight.
  double rest_from_s = 0.0, rest_to_s = 0.0;
  double rest_vel_rms_mps = 0.0, rest_ref_vel_rms_mps = 0.0;
  double rest_vel_v_rms_mps = 0.0, rest_ref_vel_v_rms_mps = 0.0;
  /// In flight up to the glitch: RMS over `imu_consistency_window_s` windows
  /// of a vertical velocity's change minus the IMU's vertical acceleration
  /// integrated through our attitude -- ours (what our GPS and barometer
  /// corrections add) and the reference's (what it holds that the log's IMU
  /// does not explain).
  double vz_change_vs_imu_rms_mps = 0.0, ref_vz_change_vs_imu_rms_mps = 0.0;
  /// Versus the reference over the whole log.
  double pos_h_rms_all_m = 0.0, pos_v_rms_all_m = 0.0, vel_rms_all_mps = 0.0;
  /// The reference's height datum minus ours (removed before comparing heights).
  double reference_height_offset_m = 0.0;
  std::optional<double> glitch_t_s;  ///< start of the first glitch (log time)
  /// After the glitch: the largest horizontal distance between the GPS fix
  /// and our estimate, and between the GPS fix and the onboard reference.
  double glitch_gps_distance_m = 0.0, glitch_reference_gps_distance_m = 0.0;
  double max_jump_m = 0.0;  ///< largest change of the estimate between IMU steps, beyond its motion
  double max_jump_before_glitch_m = 0.0;
  int gps_rejected = 0;
  int gps_used = 0;
  bool has_reference = false;      ///< some onboard samples were compared with ours
  bool log_has_reference = false;  ///< the log holds an onboard estimate at all
  bool finite = true;              ///< no NaN anywhere
  int compared = 0;
  std::optional<HardIronFit> hard_iron;  ///< when fitted [uT]
  std::vector<ReplayTrackRow> track;     ///< every IMU step once initialised
};

[[nodiscard]] ReplayReport replay(const FlightLog& log, const EstimatorParams& params,
                                  const ReplayOptions& options = {});

}  // namespace aerie::estimation
