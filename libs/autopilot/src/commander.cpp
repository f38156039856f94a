#include "aerie/autopilot/commander.hpp"

#include <cmath>

namespace aerie::autopilot {

using mavlink::MavResult;
using mavlink::Px4Mode;
using params::Bounds;

CommanderParams CommanderParams::read(const params::Reader& r) {
  CommanderParams p;
  p.offboard_stream_s = r.number("offboard_stream_s", Bounds::closed(0, 60));
  p.offboard_min_rate_hz = r.number("offboard_min_rate_hz", Bounds::closed(0.1, 1000));
  p.offboard_loss_timeout_s = r.number("offboard_loss_timeout_s", Bounds::closed(0.1, 60));
  const std::string action = r.choice("offboard_loss_action", {"land", "hold", "return"});
  p.offboard_loss_action = action == "land"   ? Px4Mode::kLand
                           : action == "hold" ? Px4Mode::kHold
                                              : Px4Mode::kReturn;
  p.disarm_after_land_s = r.number("disarm_after_land_s", Bounds::closed(0.1, 600));
  r.finish();
  return p;
}

Commander::Commander(CommanderParams p) : p_(p) {}

void Commander::setpoint_received(Timestamp t) {
  const double max_gap_s = 1.0 / p_.offboard_min_rate_hz;
  if (!last_setpoint_ || (t - *last_setpoint_).seconds() > max_gap_s) stream_since_ = t;
  last_setpoint_ = t;
}

bool Commander::stream_alive(Timestamp t) const {
  if (!last_setpoint_ || !stream_since_) return false;
  return (t - *last_setpoint_).seconds() <= 1.0 / p_.offboard_min_rate_hz &&
         (t - *stream_since_).seconds() >= p_.offboard_stream_s;
}

CommandOutcome Commander::command(Timestamp t, const mavlink::CommandLong& c,
                                  const Preflight& preflight) {
  switch (static_cast<mavlink::MavCmd>(c.command)) {
    case mavlink::MavCmd::kComponentArmDisarm:
      return arm_disarm(t, c, preflight);
    case mavlink::MavCmd::kDoSetMode:
      return set_mode(t, c);
  }
  return {MavResult::kUnsupported, "command " + std::to_string(c.command) + " is not supported"};
}

CommandOutcome Commander::arm_disarm(Timestamp t, const mavlink::CommandLong& c,
                                     const Preflight& pre) {
  const bool forced = c.param2 == mavlink::kForceArmDisarm;
  if (c.param1 == 1.0f) {
    if (armed_) return {MavResult::kAccepted, "already armed"};
    if (!pre.ok && !forced) return {MavResult::kDenied, "arming refused: " + pre.reason};
    if (mode_ == Px4Mode::kOffboard && !stream_alive(t)) {
      return {MavResult::kDenied, "arming refused: no offboard setpoint stream"};
    }
    armed_ = true;
    landed_since_.reset();
    say(t, 6, std::string("armed in ") + mavlink::to_string(mode_));
    return {MavResult::kAccepted, "armed"};
  }
  if (c.param1 == 0.0f) {
    if (!armed_) return {MavResult::kAccepted, "already disarmed"};
    if (!landed_ && !forced) return {MavResult::kDenied, "disarming refused: not landed"};
    armed_ = false;
    say(t, 6, forced && !landed_ ? "disarmed in the air (forced)" : "disarmed");
    return {MavResult::kAccepted, "disarmed"};
  }
  return {MavResult::kDenied, "param1 must be 1 (arm) or 0 (disarm)"};
}

CommandOutcome Commander::set_mode(Timestamp t, const mavlink::CommandLong& c) {
  // The params are floats from the wire: anything but a byte is no mode.
  const auto as_byte = [](float v) {
    return std::isfinite(v) && v >= 0.0f && v <= 255.0f ? static_cast<uint8_t>(v) : uint8_t{0};
  };
  if ((as_byte(c.param1) & mavlink::kModeFlagCustomModeEnabled) == 0) {
    return {MavResult::kUnsupported, "only custom (PX4) modes are supported"};
  }
  const auto wanted = mavlink::px4_mode_of(as_byte(c.param2), as_byte(c.param3));
  if (!wanted) return {MavResult::kUnsupported, "unknown mode"};
  if (*wanted == Px4Mode::kOffboard && !stream_alive(t)) {
    return {MavResult::kDenied, "OFFBOARD refused: setpoints must stream first"};
  }
  if (*wanted != mode_) {
    say(t, 6,
        std::string("mode ") + mavlink::to_string(mode_) + " -> " + mavlink::to_string(*wanted));
    mode_ = *wanted;
  }
  return {MavResult::kAccepted, mavlink::to_string(mode_)};
}

void Commander::update(Timestamp t, bool landed) {
  landed_ = landed;
  if (mode_ == Px4Mode::kOffboard &&
      (!last_setpoint_ || (t - *last_setpoint_).seconds() > p_.offboard_loss_timeout_s)) {
    mode_ = p_.offboard_loss_action;
    say(t, 4, std::string("offboard lost: failsafe ") + mavlink::to_string(mode_));
  }
  if (!armed_ || !landed) {
    landed_since_.reset();
    return;
  }
  if (!landed_since_) landed_since_ = t;
  if ((t - *landed_since_).seconds() >= p_.disarm_after_land_s) {
    armed_ = false;
    landed_since_.reset();
    say(t, 6, "landed: disarmed");
  }
}

mavlink::Heartbeat Commander::heartbeat() const {
  mavlink::Heartbeat h;
  h.type = mavlink::kTypeQuadrotor;
  h.autopilot = mavlink::kAutopilotPx4;
  h.base_mode = mavlink::kModeFlagCustomModeEnabled | mavlink::kModeFlagStabilizeEnabled |
                mavlink::kModeFlagGuidedEnabled | (armed_ ? mavlink::kModeFlagSafetyArmed : 0);
  h.custom_mode = mavlink::px4_custom_mode(mode_);
  h.system_status =
      static_cast<uint8_t>(armed_ ? mavlink::MavState::kActive : mavlink::MavState::kStandby);
  return h;
}

void Commander::say(Timestamp t, uint8_t severity, std::string text) {
  events_.push_back({t, severity, std::move(text)});
  // A link that is never read keeps the latest only.
  constexpr size_t kMaxEvents = 64;
  while (events_.size() > kMaxEvents) events_.pop_front();
}

std::vector<CommanderEvent> Commander::take_events() {
  std::vector<CommanderEvent> out(events_.begin(), events_.end());
  events_.clear();
  return out;
}

}  // namespace aerie::autopilot
