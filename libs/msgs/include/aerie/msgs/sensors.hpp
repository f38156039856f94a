#pragma once
/// Sensor samples as the flight stack receives them. Each carries the time it
/// was sampled (`t`, not the time it arrived: consumers compensate latency) and
/// is expressed in aerie's frames (body FLU, world ENU) and SI units, with the
/// exception of geodetic coordinates in degrees.

#include <Eigen/Core>
#include <array>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

/// Inertial measurement in the IMU (= body B) frame.
struct ImuSample {
  Timestamp t;
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  ///< angular rate [rad/s]
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();  ///< specific force [m/s^2]; +g up at rest
};

enum class GpsFixType { kNone = 0, kFix2d = 2, kFix3d = 3 };

/// GNSS receiver output: geodetic position of the antenna and its velocity.
struct GpsFix {
  Timestamp t;
  GpsFixType fix = GpsFixType::kNone;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;                             ///< height above the WGS84 ellipsoid [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< velocity, east north up [m/s]
  double h_acc_m = 0.0;  ///< receiver-reported 1-sigma horizontal accuracy [m]
  double v_acc_m = 0.0;  ///< receiver-reported 1-sigma vertical accuracy [m]
  double vel_acc_mps = 0.0;
};

struct BaroSample {
  Timestamp t;
  double pressure_pa = 0.0;
  double temperature_c = 15.0;
};

/// Magnetic field in the magnetometer frame (mounted aligned with B) [uT].
struct MagSample {
  Timestamp t;
  Eigen::Vector3d m_B_uT = Eigen::Vector3d::Zero();
};

/// Rotor speeds measured by counting back-EMF zero crossings over a window.
struct RpmSample {
  Timestamp t;  ///< end of the counting window
  std::array<double, 4> rpm{};
};

struct BatteryStatus {
  Timestamp t;
  double voltage_v = 0.0;
  double current_a = 0.0;  ///< positive when discharging
};

enum class ChargerState { kDisconnected, kConstantCurrent, kConstantVoltage, kFull, kFault };

struct ChargerStatus {
  Timestamp t;
  ChargerState state = ChargerState::kDisconnected;
  double current_a = 0.0;  ///< into the battery
  double voltage_v = 0.0;  ///< at the charge contacts
};

}  // namespace aerie::msgs
