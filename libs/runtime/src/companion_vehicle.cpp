#include "aerie/runtime/companion_vehicle.hpp"

#include <algorithm>
#include <cstdio>

namespace aerie::runtime {

std::vector<msgs::BatteryStatus> CompanionVehicle::take_battery(Timestamp now) {
  if (!view_.battery_v) return {};
  const std::pair<double, double> va{*view_.battery_v, view_.battery_a.value_or(0.0)};
  if (last_battery_ == va) return {};
  last_battery_ = va;
  msgs::BatteryStatus b;
  b.t = now;
  b.voltage_v = va.first;
  b.current_a = va.second;
  return {b};
}

std::vector<msgs::ChargerStatus> CompanionVehicle::take_charger(Timestamp now) {
  if (last_charging_ == view_.charging && !view_.charging) return {};
  last_charging_ = view_.charging;
  msgs::ChargerStatus c;
  c.t = now;
  if (view_.charging) {
    c.state = msgs::ChargerState::kConstantCurrent;
    c.current_a = std::max(0.0, -view_.battery_a.value_or(0.0));  // into the pack
    c.voltage_v = view_.battery_v.value_or(0.0);
  }
  return {c};
}

void CompanionVehicle::set_camera(bool on) {
  camera_on_ = on;
  if (!on) early_.clear();
}

std::vector<msgs::CameraFrame> CompanionVehicle::take_camera(Timestamp now) {
  std::vector<msgs::CameraFrame> arrived = camera_.take(now);
  if (!arrived.empty()) last_frame_ = now;
  if (!camera_on_) return {};
  for (auto& f : arrived) early_.push_back(std::move(f));
  // Handed on once the companion's clock (the autopilot's) has reached them.
  const auto later = std::stable_partition(early_.begin(), early_.end(),
                                           [&](const msgs::CameraFrame& f) { return f.t <= now; });
  std::vector<msgs::CameraFrame> out(std::make_move_iterator(early_.begin()),
                                     std::make_move_iterator(later));
  early_.erase(early_.begin(), later);
  return out;
}

std::string CompanionVehicle::camera_problem(Timestamp now, double timeout_s) const {
  std::string what;
  if (camera_.ended()) {
    what = "the navigation camera has stopped";
  } else if (!last_frame_) {
    what = "the navigation camera has delivered no frame yet";
  } else if (const double silent_s = (now - *last_frame_).seconds(); silent_s > timeout_s) {
    char text[96];
    std::snprintf(text, sizeof text, "the navigation camera has delivered no frame for %.1f s",
                  silent_s);
    what = text;
  } else {
    return "";
  }
  const std::string& why = camera_.last_error();
  return why.empty() ? what : what + " (" + why + ")";
}

}  // namespace aerie::runtime
