#pragma once
/// Fault injection on a timeline, driven from the scenario's `faults` list:
///
///   faults:
///     - {type: gps_outage, at_s: 120, duration_s: 10}
///     - {type: gps_glitch, at_s: 200, duration_s: 30, offset_m: [5, 0, 0]}
///     - {type: sensor_dropout, at_s: 50, duration_s: 2, sensor: baro}
///     - {type: sensor_stuck, at_s: 50, duration_s: 2, sensor: imu}
///     - {type: mag_disturbance, at_s: 80, duration_s: 5, field_ut: [30, 0, 0]}
///     - {type: motor_degradation, at_s: 0, motor: 2, efficiency: 0.7}
///     - {type: battery_capacity_loss, at_s: 300, fraction: 0.3}
///     - {type: wind_gust, at_s: 100, duration_s: 3, velocity_mps: [5, 0, 0]}
///     - {type: power_drain, at_s: 700, duration_s: 150, power_w: 400}
///     - {type: battery_resistance, at_s: 2000, resistance_ohm: 0.05}
///     - {type: computer_reset, at_s: 900}
///     - {type: motor_thrust_loss, at_s: 5, motor: 1, fraction: 0.4}
///     - {type: camera_exposure, at_s: 60, duration_s: 20, gain: 0.05}
///     - {type: imu_bias_jump, at_s: 30, accel_mps2: [0, 0, 0.8], gyro_radps: [0.02, 0, 0]}
///     - {type: imu_vibration, at_s: 30, duration_s: 60, accel_rms_mps2: 2.0, gyro_rms_radps: 0.05}
///     - {type: baro_drift, at_s: 30, rate_mps: 0.2}
///     - {type: gps_multipath, at_s: 30, duration_s: 120, jump_m: 4, interval_s: 10, length_s: 3}
///     - {type: storage_full, at_s: 600, duration_s: 3600}
///
/// `duration_s` is optional (default: until the end of the run); a capacity
/// loss and a computer reset happen once at `at_s`. With `after_liftoff: N`
/// the times count from the vehicle's N-th liftoff (B 1 m above the ground
/// after a rest; hops count), so a fault can be aimed at one flight of a long
/// run whatever the timeline before it.
///
/// - power_drain: an extra electrical load on the battery (a payload heater
///   stuck on, a shorted servo), in the air and on the ground.
/// - battery_resistance: series resistance added to the pack (a damaged cell,
///   a loose power connector): the voltage sags under load.
/// - computer_reset: the on-board computer reboots; the simulator does not act
///   on it, the SITL harness restarts the autonomy engine from its storage.
/// - motor_thrust_loss: one rotor gives `fraction` less thrust (and torque)
///   at the same speed: a chipped or cracked propeller, which the rotor-speed
///   sensor does not see (motor_degradation, a slow motor, it does).
/// - camera_exposure: the image's brightness times `gain` (0.05: a sudden
///   shadow or an exposure fault; 20: the sun in the lens, saturated).
/// - imu_bias_jump: the IMU's biases step by the given amounts (a shock).
/// - imu_vibration: white noise of the given rms added to each IMU sample (a
///   loose mount, a damaged propeller shaking the frame).
/// - baro_drift: the barometric altitude drifts at `rate_mps` from the start
///   (weather, a sensor heating up).
/// - gps_multipath: horizontal jumps of `jump_m` in a random direction, about
///   every `interval_s`, each lasting about `length_s` (both exponential):
///   reflections off buildings or trees near the station.
/// - storage_full: the engine's storage takes no writes (a full disk); like a
///   computer reset, acted on by the SITL harness.
///
/// With `phase: P` (takeoff, mission, approach, final_descent, charging) and
/// `flight: N` (default 1), `at_s` counts from the moment flight N enters
/// that phase (final_descent: the vehicle below 1 m above the pad while
/// landing; charging: the charging period after flight N): the fault matrix
/// aims each fault at a phase this way.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/core/timestamp.hpp"

namespace aerie::sim {

enum class FaultType {
  kGpsOutage,
  kGpsGlitch,
  kSensorDropout,
  kSensorStuck,
  kMagDisturbance,
  kMotorDegradation,
  kBatteryCapacityLoss,
  kWindGust,
  kPowerDrain,
  kBatteryResistance,
  kComputerReset,
  kMotorThrustLoss,
  kCameraExposure,
  kImuBiasJump,
  kImuVibration,
  kBaroDrift,
  kGpsMultipath,
  kStorageFull,
  kLinkDown,     ///< the pad's WiFi link to the station is lost
  kStationDown,  ///< the base-station computer does not answer
};

/// The phase of a flight a fault can be aimed at.
enum class FaultPhase { kNone, kTakeoff, kMission, kApproach, kFinalDescent, kCharging };
/// The phases a fault can be aimed at (`phase:`), in flight order.
inline constexpr std::array<FaultPhase, 5> kFaultPhases{
    FaultPhase::kTakeoff, FaultPhase::kMission, FaultPhase::kApproach, FaultPhase::kFinalDescent,
    FaultPhase::kCharging};

[[nodiscard]] std::string_view to_string(FaultPhase p);

enum class SensorId { kImu, kGps, kBaro, kMag, kRpm, kPower, kCamera };

struct Fault {
  FaultType type = FaultType::kGpsOutage;
  double at_s = 0.0;
  double duration_s = std::numeric_limits<double>::infinity();
  SensorId sensor = SensorId::kImu;
  int motor = 0;
  /// efficiency, capacity or thrust fraction, drain [W], resistance [ohm],
  /// exposure gain, baro drift rate [m/s], multipath jump [m], vibration's
  /// accelerometer rms [m/s^2]
  double value = 0.0;
  double interval_s = 0.0, length_s = 0.0;  ///< multipath: mean time between and of jumps
  double gyro_rms_radps = 0.0;              ///< vibration
  int after_liftoff = 0;                    ///< 0: at_s from the start; N: from the N-th liftoff
  FaultPhase phase = FaultPhase::kNone;     ///< or from flight `flight` entering this phase
  int flight = 1;
  std::optional<double> liftoff_s;  ///< when that liftoff (or phase) happened [s]
  /// offset [m], gust [m/s], field [uT], accelerometer bias jump [m/s^2]
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_jump_radps = Eigen::Vector3d::Zero();  ///< gyro bias jump

  /// When it starts (infinite while its liftoff or phase has not happened).
  [[nodiscard]] double start_s() const {
    if (after_liftoff == 0 && phase == FaultPhase::kNone) return at_s;
    return liftoff_s ? *liftoff_s + at_s : std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] bool active(Timestamp t) const {
    const double s = t.seconds();
    return s >= start_s() && s < start_s() + duration_s;
  }
};

class FaultTimeline {
 public:
  FaultTimeline() = default;
  explicit FaultTimeline(std::vector<Fault> faults) : faults_(std::move(faults)) {}

  /// The first fault of `type` active at t (for a sensor fault: on `sensor`).
  [[nodiscard]] const Fault* active(FaultType type, Timestamp t) const;
  [[nodiscard]] const Fault* active(FaultType type, SensorId sensor, Timestamp t) const;
  [[nodiscard]] const std::vector<Fault>& faults() const { return faults_; }
  /// The vehicle's n-th liftoff happened at t: faults counted from it start.
  void on_liftoff(int n, Timestamp t) {
    for (Fault& f : faults_) {
      if (f.after_liftoff == n && f.phase == FaultPhase::kNone) f.liftoff_s = t.seconds();
    }
  }
  /// Flight `flight` entered `phase` at t (the first time counts).
  void on_phase(FaultPhase phase, int flight, Timestamp t) {
    for (Fault& f : faults_) {
      if (f.phase == phase && f.flight == flight && !f.liftoff_s) f.liftoff_s = t.seconds();
    }
  }

 private:
  std::vector<Fault> faults_;
};

/// Reads a `faults` list entry.
[[nodiscard]] Fault read_fault(const params::Reader& r);

}  // namespace aerie::sim
