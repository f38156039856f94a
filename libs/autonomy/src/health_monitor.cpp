#include "aerie/autonomy/health_monitor.hpp"

#include <algorithm>

namespace aerie::autonomy {

std::string preflight_problems(const msgs::EstimatorHealth& h) {
  const std::pair<bool, const char*> flags[] = {{!h.initialised, "not_initialised"},
                                                {h.initialised && !h.valid, "invalid"},
                                                {h.imu_timeout, "imu_timeout"},
                                                {h.imu_stuck, "imu_stuck"},
                                                {h.gps_timeout, "gps_timeout"},
                                                {h.gps_lost, "gps_lost"},
                                                {h.gps_inconsistent, "gps_inconsistent"},
                                                {h.baro_timeout, "baro_timeout"},
                                                {h.mag_timeout, "mag_timeout"},
                                                {h.mag_disturbed, "mag_disturbed"},
                                                {h.diverged, "diverged"},
                                                {h.uncertain, "uncertain"}};
  std::string out;
  for (const auto& [set, name] : flags) {
    if (!set) continue;
    if (!out.empty()) out += ',';
    out += name;
  }
  return out;
}

void HealthMonitor::warn(const std::string& name, bool on) {
  const auto it = std::find(active_.begin(), active_.end(), name);
  if (on && it == active_.end()) {
    active_.push_back(name);
    changed_.push_back(name);
  } else if (!on && it != active_.end()) {
    active_.erase(it);
    changed_.push_back("~" + name);
  }
}

std::vector<Event> HealthMonitor::update(const VehicleInputs& in, bool airborne) {
  // The time since the last update, from the timestamps (none before the
  // first: nothing has lasted yet).
  const double dt = last_update_ ? std::max(0.0, (in.t - *last_update_).seconds()) : 0.0;
  last_update_ = in.t;
  changed_.clear();
  std::vector<Event> events;
  // The estimate: lost when invalid for state_lost_s in the air.
  invalid_s_ = airborne && !in.state.valid ? invalid_s_ + dt : 0.0;
  if (!airborne) lost_reported_ = false;
  if (invalid_s_ >= p_.state_lost_s && !lost_reported_ && !in.emergency_controller) {
    events.push_back(Event::kStateEstimateLost);
    lost_reported_ = true;
  }
  // Holding position, in the air on a valid estimate (the emergency
  // controller flies without a reference).
  const bool tracking =
      airborne && in.armed && !in.motors_idle && in.state.valid && !in.emergency_controller;
  // (A hold is judged over time: an update with none passed says nothing.)
  if (dt > 0.0 &&
      hold_.update(dt, in.reference.p_WB.head<2>(), in.state.p_WB.head<2>(), tracking) &&
      !hold_reported_) {
    events.push_back(Event::kPositionNotHeld);
    hold_reported_ = true;
  }
  const auto& h = in.health;
  // On the pad the navigation sensors are off while charging: only in the air.
  warn("imu_timeout", airborne && h.imu_timeout);
  warn("imu_stuck", airborne && h.imu_stuck);
  warn("accel_inconsistent", airborne && h.accel_inconsistent);
  warn("gps_lost", airborne && h.gps_lost);
  warn("gps_inconsistent", airborne && h.gps_inconsistent);
  warn("mag_disturbed", airborne && h.mag_disturbed);
  warn("baro_timeout", airborne && h.baro_timeout);
  warn("estimator_diverged", h.diverged);
  // The camera: frames must keep coming while it is on.
  camera_on_s_ = in.camera_on ? camera_on_s_ + dt : 0.0;
  camera_failing_ = camera_on_s_ > p_.camera_grace_s && in.camera_rate_hz < p_.min_camera_rate_hz;
  warn("camera_rate_low", camera_failing_);
  // Motors: a rotor that does not turn while the others fly.
  bool slow = false;
  if (in.armed && in.rpm && airborne) {
    for (double r : in.rpm->rpm) slow = slow || r < p_.min_armed_rpm;
  }
  // Held a while: the first RPM windows after a spin-up still count the idle.
  slow_s_ = slow ? slow_s_ + dt : 0.0;
  warn("motor_rpm_low", slow_s_ >= p_.motor_rpm_low_s);
  return events;
}

}  // namespace aerie::autonomy
