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

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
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
};

enum class SensorId { kImu, kGps, kBaro, kMag, kRpm, kPower, kCamera };

struct Fault {
  FaultType type = FaultType::kGpsOutage;
  double at_s = 0.0;
  double duration_s = std::numeric_limits<double>::infinity();
  SensorId sensor = SensorId::kImu;
  int motor = 0;
  double value = 0.0;  ///< efficiency, capacity fraction, drain [W] or resistance [ohm]
  int after_liftoff = 0;  ///< 0: at_s from the start; N: from the N-th liftoff
  std::optional<double> liftoff_s;  ///< when that liftoff happened [s]
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  ///< offset [m], gust [m/s], field [uT]

  /// When it starts (infinite while its liftoff has not happened).
  [[nodiscard]] double start_s() const {
    if (after_liftoff == 0) return at_s;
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
      if (f.after_liftoff == n) f.liftoff_s = t.seconds();
    }
  }

 private:
  std::vector<Fault> faults_;
};

/// Reads a `faults` list entry.
[[nodiscard]] Fault read_fault(const params::Reader& r);

}  // namespace aerie::sim
