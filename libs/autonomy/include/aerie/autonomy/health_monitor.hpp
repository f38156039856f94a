#pragma once
/// Health monitor (F´-style: one place that watches everything and raises
/// events): the state estimate (its validity and sensor timeouts), the
/// camera's frame rate while it is on, and the motors' measured speed while
/// armed. A lost estimate in the air becomes `Event::kStateEstimateLost`
/// (the engine hands over to the emergency landing controller); the rest are
/// warnings the engine logs as they start and end.

#include <optional>
#include <string>
#include <vector>

#include "aerie/autonomy/master.hpp"
#include "aerie/autonomy/position_hold.hpp"
#include "aerie/autonomy/vehicle_io.hpp"

namespace aerie::autonomy {

struct HealthParams {
  double state_lost_s = 0.25;
  double min_camera_rate_hz = 3.0;
  /// The camera on this long before its rate is judged (the rate is counted
  /// over the last 2 s of frames) [s].
  double camera_grace_s = 2.0;
  double min_armed_rpm = 500.0;  ///< a rotor slower than this while armed has failed
  /// ... for this long: the first RPM windows after a spin-up still count the idle [s].
  double motor_rpm_low_s = 0.5;
  PositionHoldParams hold;
};

/// The estimator's health flags that forbid a takeoff, by name and comma
/// separated ("" when clear): not initialised or invalid, any sensor timed
/// out, lost, stuck or inconsistent, a disturbed magnetometer, a diverged or
/// uncertain filter. The pre-flight check of the takeoff (PX4 refuses to arm
/// on the same conditions).
[[nodiscard]] std::string preflight_problems(const msgs::EstimatorHealth& h);

class HealthMonitor {
 public:
  explicit HealthMonitor(const HealthParams& p) : p_(p), hold_(p.hold) {}

  /// One 20 Hz tick; `airborne` whether the master means the vehicle to fly.
  /// Returns the events raised.
  std::vector<Event> update(const VehicleInputs& in, bool airborne);

  /// Warnings that began (name) or ended ("~name") at the last update.
  [[nodiscard]] const std::vector<std::string>& warnings_changed() const { return changed_; }
  [[nodiscard]] bool state_lost() const { return lost_reported_; }
  /// The camera is on and has delivered too few frames (camera_rate_low).
  [[nodiscard]] bool camera_failing() const { return camera_failing_; }
  /// The position-hold test starts over (the master changed state: a new
  /// state gets its own chance, and its own event).
  void rearm_position_hold() {
    hold_.rearm();
    hold_reported_ = false;
  }
  /// The largest horizontal tracking error so far [m].
  [[nodiscard]] double worst_tracking_m() const { return hold_.worst_m(); }

 private:
  void warn(const std::string& name, bool on);

  HealthParams p_;
  std::optional<Timestamp> last_update_;
  double invalid_s_ = 0.0;
  double camera_on_s_ = 0.0;
  double slow_s_ = 0.0;
  bool lost_reported_ = false;
  bool camera_failing_ = false;
  PositionHoldMonitor hold_;
  bool hold_reported_ = false;
  std::vector<std::string> active_, changed_;
};

}  // namespace aerie::autonomy
