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

namespace aerie::estimation {

struct ReferenceSample {
  Timestamp t;
  double lat_deg, lon_deg, alt_m;
  Eigen::Vector3d v_W;  ///< ENU
};

struct FlightLog {
  std::vector<msgs::ImuSample> imu;
  std::vector<msgs::GpsFix> gps;
  std::vector<msgs::MagSample> mag;
  std::vector<msgs::BaroSample> baro;
  std::vector<ReferenceSample> reference;  ///< empty when the log has none
};

/// Reads IMU.txt, GPS.txt, MAG.txt and (if present) NTUN.txt and
/// GPOSonboard.txt from `dir`. Malformed or truncated rows give an error
/// naming the file and line.
[[nodiscard]] Result<FlightLog> read_inertialnav_log(const std::string& dir);

struct ReplayOptions {
  double declination_deg = 8.5;  ///< site field (the f450 log: Colorado, NOAA WMM)
  double inclination_deg = 66.0;
};

struct ReplayReport {
  double duration_s = 0.0;
  double pos_h_rms_m = 0.0, pos_v_rms_m = 0.0, vel_rms_mps = 0.0;  ///< vs the reference
  double max_jump_m = 0.0;  ///< largest change of the estimate between IMU steps, beyond its motion
  int gps_rejected = 0;
  int gps_used = 0;
  bool has_reference = false;
  bool finite = true;  ///< no NaN anywhere
  int compared = 0;
};

[[nodiscard]] ReplayReport replay(const FlightLog& log, const EstimatorParams& params,
                                  const ReplayOptions& options = {});

}  // namespace aerie::estimation
