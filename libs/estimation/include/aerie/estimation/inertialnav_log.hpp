#pragma once
/// Reader of real flight logs in the InertialNav text format (the logs of
/// ../shared/data/flight-logs; column meanings in their README): IMU, GPS,
/// MAG and NTUN (barometric altitude) tables, and where present the onboard
/// estimator's position and velocity (GPOSonboard) as a reference. The
/// autopilot's frames (body FRD, navigation NED) are converted to aerie's
/// (FLU, ENU) here, at the reader, never inside the filter.

#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/msgs/sensors.hpp"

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

}  // namespace aerie::estimation
