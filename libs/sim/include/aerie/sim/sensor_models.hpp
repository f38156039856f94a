#pragma once
/// Sensor models of the simulator. Each has its own rate and latency (in its
/// params), draws its noise from its own seeded stream, and turns true
/// quantities into the message the flight stack receives (`msgs/sensors.hpp`).
/// Units of the noise parameters are stated per field; `noise_scale` (from the
/// scenario) multiplies every noise term of a sensor.

#include <Eigen/Core>
#include <optional>

#include "aerie/core/params.hpp"
#include "aerie/core/random.hpp"
#include "aerie/msgs/sensors.hpp"

namespace aerie::sim {

struct ImuParams {
  friend bool operator==(const ImuParams&, const ImuParams&) = default;
  double rate_hz = 200.0;
  double latency_s = 0.0;
  double gyro_noise_density = 3.394e-4;     ///< [rad/s/sqrt(Hz)]
  double gyro_bias_random_walk = 3.879e-5;  ///< [rad/s^2/sqrt(Hz)]
  double gyro_turn_on_bias = 8.7e-3;        ///< 1-sigma initial bias [rad/s]
  double accel_noise_density = 4.0e-3;      ///< [m/s^2/sqrt(Hz)]
  double accel_bias_random_walk = 6.0e-3;   ///< [m/s^3/sqrt(Hz)]
  double accel_turn_on_bias = 0.196;        ///< 1-sigma initial bias [m/s^2]
  double noise_scale = 1.0;
  [[nodiscard]] static ImuParams read(const params::Reader& r);
};

/// White noise plus wandering biases, discretised at the sample period. Each
/// bias is a first-order Gauss-Markov process whose steady spread is the
/// turn-on bias and whose short-term increments are the datasheet's bias
/// random walk q (tau = 2 sigma^2 / q^2: 36 min for the accelerometer, 28 h
/// for the gyro of the default IMU). A pure random walk would be unbounded:
/// over a day of flights the accelerometer bias would wander by metres per
/// second squared, which no real sensor does (its in-run bias stays within
/// its specification).
class ImuModel {
 public:
  ImuModel(const ImuParams& p, Rng rng);
  [[nodiscard]] msgs::ImuSample sample(Timestamp t, const Eigen::Vector3d& w_B,
                                       const Eigen::Vector3d& f_B);
  [[nodiscard]] const Eigen::Vector3d& gyro_bias() const { return b_g_; }
  [[nodiscard]] const Eigen::Vector3d& accel_bias() const { return b_a_; }
  [[nodiscard]] const ImuParams& params() const { return p_; }

 private:
  ImuParams p_;
  Rng rng_;
  Eigen::Vector3d b_g_, b_a_;
};

struct GpsParams {
  friend bool operator==(const GpsParams&, const GpsParams&) = default;
  double rate_hz = 10.0;
  double latency_s = 0.05;
  Eigen::Vector3d antenna_B = Eigen::Vector3d(0.0, 0.0, 0.12);  ///< antenna offset in B [m]
  double white_h_m = 0.3;  ///< white noise, per horizontal axis [m]
  double white_v_m = 0.5;  ///< white noise, vertical [m]
  double drift_h_m = 0.7;  ///< stationary std of the Gauss-Markov error, per horizontal axis [m]
  double drift_v_m = 1.2;  ///< same, vertical [m]
  double drift_tau_s = 300.0;        ///< correlation time of that error [s]
  double velocity_noise_mps = 0.05;  ///< white noise per axis [m/s]
  double noise_scale = 1.0;
  [[nodiscard]] static GpsParams read(const params::Reader& r);
};

/// Position: truth + first-order Gauss-Markov drift + white noise; velocity:
/// truth + white noise. Output geodetic (through the scenario's origin).
class GpsModel {
 public:
  GpsModel(const GpsParams& p, Rng rng);
  /// Draws the error for one sample period and returns the ENU position error.
  [[nodiscard]] Eigen::Vector3d next_position_error(double dt);
  [[nodiscard]] Eigen::Vector3d next_velocity_error();
  [[nodiscard]] const Eigen::Vector3d& drift() const { return drift_; }
  [[nodiscard]] const GpsParams& params() const { return p_; }

 private:
  GpsParams p_;
  Rng rng_;
  Eigen::Vector3d drift_;
};

struct BaroParams {
  friend bool operator==(const BaroParams&, const BaroParams&) = default;
  double rate_hz = 50.0;
  double latency_s = 0.02;
  double noise_m = 0.15;  ///< white noise as height [m]
  double drift_m = 0.5;   ///< Gauss-Markov drift as height [m]
  double drift_tau_s = 600.0;
  double noise_scale = 1.0;
  [[nodiscard]] static BaroParams read(const params::Reader& r);
};

/// Pressure from the ISA (International Standard Atmosphere, troposphere) at
/// the true height plus drift and noise expressed as height.
class BaroModel {
 public:
  BaroModel(const BaroParams& p, Rng rng);
  [[nodiscard]] msgs::BaroSample sample(Timestamp t, double altitude_msl_m, double dt);
  [[nodiscard]] const BaroParams& params() const { return p_; }

 private:
  BaroParams p_;
  Rng rng_;
  double drift_ = 0.0;
};

/// ISA pressure at a height above mean sea level [Pa], and its inverse [m].
[[nodiscard]] double isa_pressure_pa(double altitude_m);
[[nodiscard]] double isa_altitude_m(double pressure_pa);

struct MagParams {
  friend bool operator==(const MagParams&, const MagParams&) = default;
  double rate_hz = 50.0;
  double latency_s = 0.01;
  double noise_ut = 0.3;                                           ///< white noise per axis [uT]
  Eigen::Vector3d hard_iron_ut = Eigen::Vector3d(4.0, -2.5, 1.5);  ///< constant offset in B [uT]
  double noise_scale = 1.0;
  [[nodiscard]] static MagParams read(const params::Reader& r);
};

class MagModel {
 public:
  MagModel(const MagParams& p, Rng rng);
  [[nodiscard]] msgs::MagSample sample(Timestamp t, const Eigen::Vector3d& field_B_ut);
  [[nodiscard]] const MagParams& params() const { return p_; }

 private:
  MagParams p_;
  Rng rng_;
};

struct RpmParams {
  friend bool operator==(const RpmParams&, const RpmParams&) = default;
  double rate_hz = 10.0;  ///< one counting window per sample
  [[nodiscard]] static RpmParams read(const params::Reader& r);
};

struct PowerSensorParams {
  friend bool operator==(const PowerSensorParams&, const PowerSensorParams&) = default;
  double rate_hz = 10.0;
  double voltage_noise_v = 0.01;
  double current_noise_a = 0.1;
  [[nodiscard]] static PowerSensorParams read(const params::Reader& r);
};

struct SensorSuiteParams {
  friend bool operator==(const SensorSuiteParams&, const SensorSuiteParams&) = default;
  ImuParams imu;
  GpsParams gps;
  BaroParams baro;
  MagParams mag;
  RpmParams rpm;
  PowerSensorParams power;
  /// Reads the vehicle file's `sensors` section (subsections imu, gps, baro,
  /// mag, rpm, power).
  [[nodiscard]] static SensorSuiteParams read(const params::Reader& r);
};

}  // namespace aerie::sim
