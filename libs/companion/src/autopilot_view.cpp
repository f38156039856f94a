#include "aerie/companion/autopilot_view.hpp"

#include <algorithm>
#include <variant>

#include "aerie/mavlink/local_ned.hpp"

namespace aerie::companion {

namespace ml = mavlink;

namespace {
constexpr size_t kMaxTexts = 64;             // a reader that never takes them keeps the latest
constexpr uint8_t kLandedOnGround = 1;       // MAV_LANDED_STATE_ON_GROUND
constexpr uint8_t kLandedInAir = 2;          // MAV_LANDED_STATE_IN_AIR
constexpr uint8_t kChargeStateCharging = 7;  // MAV_BATTERY_CHARGE_STATE_CHARGING
// A time in microseconds since the autopilot's boot, within time_boot_ms's
// range (about 49 days): anything larger is no boot time, and is dropped.
bool boot_time(uint64_t time_usec) {
  return time_usec / 1000 <= UINT32_MAX;
}

}  // namespace

void TelemetryReader::clock_to(uint32_t time_boot_ms) {
  const Timestamp t = Timestamp::from_ns(static_cast<int64_t>(time_boot_ms) * 1'000'000);
  // An autopilot that rebooted starts its clock again; the companion's
  // clock never runs backwards.
  if (!view_.clock || t > *view_.clock) view_.clock = t;
}

void TelemetryReader::on_message(const ml::Message& m, ml::Endpoint from, double wall_s) {
  if (const auto* h = std::get_if<ml::Heartbeat>(&m)) {
    // The first autopilot heard is the one followed (a ground station's or
    // another companion's heartbeat says MAV_AUTOPILOT_INVALID).
    if (!view_.autopilot && h->autopilot != ml::kAutopilotInvalid) view_.autopilot = from;
    if (view_.autopilot != from) return;
    ++view_.heartbeats;
    view_.last_heartbeat_wall_s = wall_s;
    view_.armed = (h->base_mode & ml::kModeFlagSafetyArmed) != 0;
    view_.firmware = ml::autopilot_of(h->autopilot);
    view_.mode =
        view_.firmware ? ml::flight_mode_of(*view_.firmware, h->custom_mode) : std::nullopt;
    return;
  }
  if (view_.autopilot != from) return;  // only the followed autopilot's telemetry
  if (const auto* p = std::get_if<ml::LocalPositionNed>(&m)) {
    position_ = *p;
    clock_to(p->time_boot_ms);
  } else if (const auto* q = std::get_if<ml::AttitudeQuaternion>(&m)) {
    attitude_ = *q;
    clock_to(q->time_boot_ms);
  } else if (const auto* o = std::get_if<ml::Odometry>(&m)) {
    if (!boot_time(o->time_usec)) return;
    const Timestamp t = Timestamp::from_ns(static_cast<int64_t>(o->time_usec) * 1000);
    clock_to(static_cast<uint32_t>(o->time_usec / 1000));
    odometry_ = true;
    view_.estimate = ml::estimate_of(*o, t);
    return;
  } else if (const auto* i = std::get_if<ml::HighresImu>(&m)) {
    if (!boot_time(i->time_usec)) return;
    const Timestamp t = Timestamp::from_ns(static_cast<int64_t>(i->time_usec) * 1000);
    if (auto imu = ml::imu_of(*i, t)) view_.imu = *imu;
  } else if (const auto* g = std::get_if<ml::GpsRawInt>(&m)) {
    view_.gps_fix_type = g->fix_type;
    if (g->satellites_visible != UINT8_MAX) view_.gps_satellites = g->satellites_visible;
  } else if (const auto* x = std::get_if<ml::ExtendedSysState>(&m)) {
    if (x->landed_state == kLandedOnGround) view_.landed = true;
    if (x->landed_state == kLandedInAir) view_.landed = false;
  } else if (const auto* b = std::get_if<ml::BatteryStatus>(&m)) {
    if (b->voltages[0] != UINT16_MAX) view_.battery_v = b->voltages[0] * 1e-3;
    if (b->current_battery != -1) view_.battery_a = b->current_battery * 1e-2;
    if (b->battery_remaining >= 0) view_.battery_remaining = b->battery_remaining * 1e-2;
    view_.charging = b->charge_state == kChargeStateCharging;
  } else if (const auto* s = std::get_if<ml::StatusText>(&m)) {
    const auto end = std::find(s->text.begin(), s->text.end(), '\0');
    view_.texts.emplace_back(s->text.begin(), end);
    if (view_.texts.size() > kMaxTexts) view_.texts.erase(view_.texts.begin());
  }
  // The estimate is as old as the older of its two parts.
  if (!odometry_ && position_ && attitude_ && view_.clock) {
    const uint32_t ms = std::min(position_->time_boot_ms, attitude_->time_boot_ms);
    view_.estimate =
        ml::estimate_of(*position_, *attitude_, Timestamp::from_ns(int64_t{ms} * 1'000'000));
  }
}

bool TelemetryReader::link_lost(double wall_s, double timeout_s) const {
  return !view_.last_heartbeat_wall_s || wall_s - *view_.last_heartbeat_wall_s > timeout_s;
}

std::vector<std::string> TelemetryReader::take_texts() {
  std::vector<std::string> out;
  out.swap(view_.texts);
  return out;
}

}  // namespace aerie::companion
