#include "aerie/autopilot/autopilot_link.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace aerie::autopilot {

namespace ml = mavlink;

AutopilotLink::AutopilotLink(ml::Transport& transport, Commander& commander, AutopilotLinkParams p)
    : transport_(transport), commander_(commander), p_(p) {
  const Duration state = Duration::period_of(p.state_hz), status = Duration::period_of(p.status_hz);
  for (uint32_t id : {ml::AttitudeQuaternion::kId, ml::LocalPositionNed::kId, ml::HighresImu::kId})
    streams_.push_back({id, state, state, Timestamp{}});
  for (uint32_t id : {ml::ExtendedSysState::kId, ml::BatteryStatus::kId})
    streams_.push_back({id, status, status, Timestamp{}});
}

// MAV_CMD_SET_MESSAGE_INTERVAL (common.xml): param1 the message id, param2
// the interval in microseconds, -1 to stop it, 0 for its default rate.
CommandOutcome AutopilotLink::set_interval(const ml::CommandLong& c) {
  const float id = c.param1, us = c.param2;
  Stream* stream = nullptr;
  for (Stream& s : streams_)
    if (std::isfinite(id) && static_cast<double>(id) == static_cast<double>(s.id)) stream = &s;
  if (!stream) return {ml::MavResult::kUnsupported, "SET_MESSAGE_INTERVAL: not a streamed message"};
  if (us == -1.0f) {
    stream->period.reset();
  } else if (us == 0.0f) {
    stream->period = stream->default_period;
  } else if (std::isfinite(us) && us >= 1000.0f && us <= 1e8f) {  // 1 kHz to one per 100 s
    stream->period = Duration::nanoseconds(static_cast<int64_t>(std::llround(us * 1e3)));
  } else {
    return {ml::MavResult::kDenied, "SET_MESSAGE_INTERVAL: an interval of 1 ms to 100 s, -1 or 0"};
  }
  return {ml::MavResult::kAccepted, "interval set"};
}

uint32_t AutopilotLink::boot_ms(Timestamp now) {
  return static_cast<uint32_t>(std::max<int64_t>(0, now.ns() / 1'000'000));
}

void AutopilotLink::receive(Timestamp now, const Preflight& preflight, double hold_yaw,
                            int timeout_ms) {
  std::vector<ml::Frame> frames;
  (void)transport_.poll(parser_, frames, timeout_ms);  // a failed read is counted there
  for (const ml::Frame& f : frames) handle(now, f, preflight, hold_yaw);
}

void AutopilotLink::handle(Timestamp now, const ml::Frame& f, const Preflight& preflight,
                           double hold_yaw) {
  const auto m = ml::decode(f);
  if (!m) return;
  if (std::holds_alternative<ml::Heartbeat>(*m)) {
    ++stats_.heartbeats_in;
    commander_.heartbeat_received(now);  // the companion is alive (ArduPilot's GCS failsafe)
  } else if (std::holds_alternative<ml::LandingTarget>(*m)) {
    ++stats_.landing_targets;
  } else if (const auto* s = std::get_if<ml::SetPositionTargetLocalNed>(&*m)) {
    const bool for_us = s->target_system == 0 || s->target_system == p_.self.system_id;
    if (!for_us) return;
    ++stats_.setpoints;
    auto r = ml::reference_of(*s, now, hold_yaw);
    if (!r) {
      ++stats_.setpoints_refused;
      return;
    }
    setpoint_ = *r;
    commander_.setpoint_received(now);
  } else if (const auto* c = std::get_if<ml::CommandLong>(&*m)) {
    const bool for_us = c->target_system == 0 || c->target_system == p_.self.system_id;
    if (!for_us) return;
    ++stats_.commands;
    const CommandOutcome o = c->command == static_cast<uint16_t>(ml::MavCmd::kSetMessageInterval)
                                 ? set_interval(*c)
                                 : commander_.command(now, *c, preflight);
    ml::CommandAck ack;
    ack.command = c->command;
    ack.result = static_cast<uint8_t>(o.result);
    ack.target_system = f.from.system_id;
    ack.target_component = f.from.component_id;
    send(ack);
    // As PX4 does, a refusal is also said in words (its COMMAND_ACK has no room).
    if (o.result != ml::MavResult::kAccepted && !o.reason.empty()) {
      ml::StatusText st;
      st.severity = 4;  // MAV_SEVERITY_WARNING
      std::copy_n(o.reason.begin(), std::min(o.reason.size(), st.text.size()), st.text.begin());
      send(st);
    }
  }
}

void AutopilotLink::send(const ml::Message& m) {
  if (auto bytes = ml::encode(m, p_.self, sequence_++)) (void)transport_.send(*bytes);
}

namespace {

// BATTERY_STATUS's units (mV, cA, %), with its "unknown" values for what is
// not finite.
ml::BatteryStatus battery_status(const AutopilotTelemetry& tm) {
  ml::BatteryStatus b;
  if (std::isfinite(tm.battery_v))
    b.voltages[0] = static_cast<uint16_t>(std::clamp(tm.battery_v * 1000.0, 0.0, 65534.0));
  // Positive discharging, negative while charged; -1 would read "not
  // measured", so a current that rounds to it is sent as none at all.
  if (std::isfinite(tm.battery_a)) {
    const auto cA =
        static_cast<int16_t>(std::lround(std::clamp(tm.battery_a * 100.0, -32767.0, 32767.0)));
    b.current_battery = cA == -1 ? int16_t{0} : cA;
  }
  if (std::isfinite(tm.battery_remaining) && tm.battery_remaining >= 0.0)
    b.battery_remaining =
        static_cast<int8_t>(std::min(100.0, std::round(tm.battery_remaining * 100.0)));
  if (tm.charging) b.charge_state = 7;  // MAV_BATTERY_CHARGE_STATE_CHARGING
  return b;
}

}  // namespace

void AutopilotLink::send_stream(uint32_t id, uint32_t ms, const AutopilotTelemetry& tm) {
  switch (id) {
    case ml::AttitudeQuaternion::kId:
      send(ml::attitude_of(tm.estimate, ms));
      return;
    case ml::LocalPositionNed::kId:
      send(ml::local_position_of(tm.estimate, ms));
      return;
    case ml::HighresImu::kId:
      if (tm.imu) send(ml::highres_imu_of(*tm.imu));
      return;
    case ml::ExtendedSysState::kId: {
      ml::ExtendedSysState x;
      x.landed_state = tm.landed ? 1 : 2;  // MAV_LANDED_STATE_ON_GROUND, _IN_AIR
      send(x);
      return;
    }
    case ml::BatteryStatus::kId:
      send(battery_status(tm));
      return;
  }
}

std::vector<CommanderEvent> AutopilotLink::send_due(Timestamp now, const AutopilotTelemetry& tm) {
  std::vector<CommanderEvent> events = commander_.take_events();
  for (const CommanderEvent& e : events) {
    ml::StatusText st;
    st.severity = e.severity;
    std::copy_n(e.text.begin(), std::min(e.text.size(), st.text.size()), st.text.begin());
    send(st);
  }
  const uint32_t ms = boot_ms(now);
  if (now >= next_heartbeat_) {
    send(commander_.heartbeat());
    next_heartbeat_ = now + Duration::period_of(p_.heartbeat_hz);
  }
  for (Stream& s : streams_) {
    if (!s.period || now < s.next) continue;
    send_stream(s.id, ms, tm);
    s.next = now + *s.period;
  }
  return events;
}

}  // namespace aerie::autopilot
