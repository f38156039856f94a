#pragma once
/// Replay of real flight logs in the InertialNav text format (the logs of
/// ../shared/data/flight-logs; column meanings in their README): IMU, GPS,
/// MAG and NTUN (barometric altitude) tables, and where present the onboard
/// estimator's position and velocity (GPOSonboard) as a reference. The
/// autopilot's frames (body FRD, navigation NED) are converted to aerie's
/// (FLU, ENU) here, at the reader, never inside the filter.

#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/estimation/mag_calibration.hpp"

namespace aerie::estimation {

struct ReferenceSample {
  Timestamp t;
  double lat_deg, lon_deg, alt_m;
  Eigen::Vector3d v_W;  ///< ENU
};

/// How long after sampling each sensor's data reached the log (timing.txt,
/// the original harness's estimates); zero when the log does not say.
struct LogDelays {
  double gps_position_s = 0.0, gps_velocity_s = 0.0, baro_s = 0.0, mag_s = 0.0;
};

/// Samples stamped with their log (arrival) time; `delays` gives the sample time.
struct FlightLog {
  std::vector<msgs::ImuSample> imu;
  std::vector<msgs::GpsFix> gps;
  std::vector<msgs::MagSample> mag;
  std::vector<msgs::BaroSample> baro;
  std::vector<ReferenceSample> reference;  ///< empty when the log has none
  LogDelays delays;
  bool gps_velocity_ned = false;  ///< velocity from GPSraw.txt (NED) rather than speed/course
};

/// Reads IMU.txt, GPS.txt, MAG.txt and, if present, GPSraw.txt, NTUN.txt,
/// GPOSonboard.txt and timing.txt from `dir`. Malformed or truncated rows give
/// an error naming the file and line.
[[nodiscard]] Result<FlightLog> read_inertialnav_log(const std::string& dir);

struct ReplayOptions {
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
};

struct ReplayReport {
  double duration_s = 0.0;
  /// Versus the reference, up to the glitch (or the whole log without one).
  double pos_h_rms_m = 0.0, pos_v_rms_m = 0.0, vel_rms_mps = 0.0, vel_h_rms_mps = 0.0;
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
  bool has_reference = false;
  bool finite = true;  ///< no NaN anywhere
  int compared = 0;
  std::optional<HardIronFit> hard_iron;  ///< when fitted [uT]
};

[[nodiscard]] ReplayReport replay(const FlightLog& log, const EstimatorParams& params,
                                  const ReplayOptions& options = {});

}  // namespace aerie::estimation
