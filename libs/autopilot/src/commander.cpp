#include "aerie/autopilot/commander.hpp"

#include <cmath>
#include <cstdio>

namespace aerie::autopilot {

using mavlink::FlightMode;
using mavlink::MavCmd;
using mavlink::MavResult;
using params::Bounds;

namespace {

FlightMode failsafe_mode(const std::string& action) {
  return action == "land"   ? FlightMode::kLand
         : action == "hold" ? FlightMode::kHold
                            : FlightMode::kReturn;
}

}  // namespace

CommanderParams CommanderParams::read(const params::Reader& r) {
  CommanderParams p;
  p.autopilot = r.choice("autopilot", {"px4", "ardupilot"}) == "px4"
                    ? mavlink::Autopilot::kPx4
                    : mavlink::Autopilot::kArduPilot;
  p.offboard_stream_s = r.number("offboard_stream_s", Bounds::closed(0, 60));
  p.offboard_min_rate_hz = r.number("offboard_min_rate_hz", Bounds::closed(0.1, 1000));
  p.offboard_loss_timeout_s = r.number("offboard_loss_timeout_s", Bounds::closed(0.1, 60));
  p.offboard_loss_action =
      failsafe_mode(r.choice("offboard_loss_action", {"land", "hold", "return"}));
  p.gcs_failsafe_timeout_s = r.number("gcs_failsafe_timeout_s", Bounds::closed(0.1, 120));
  p.gcs_failsafe_action =
      failsafe_mode(r.choice("gcs_failsafe_action", {"land", "hold", "return"}));
  p.disarm_after_land_s = r.number("disarm_after_land_s", Bounds::closed(0.1, 600));
  p.airborne_confirm_s = r.number("airborne_confirm_s", Bounds::closed(0.0, 60));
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
  switch (static_cast<MavCmd>(c.command)) {
    case MavCmd::kComponentArmDisarm:
      return arm_disarm(t, c, preflight);
    case MavCmd::kDoSetMode:
      return set_mode(t, c, preflight);
    case MavCmd::kNavTakeoff:
      if (!px4()) return take_off(t, c);
      break;  // PX4 takes off in its own AUTO.TAKEOFF, which the fixture does not fly
    case MavCmd::kSetMessageInterval:
      break;  // the link's, not the commander's (autopilot_link.hpp)
  }
  return {MavResult::kUnsupported, "command " + std::to_string(c.command) + " is not supported"};
}

CommandOutcome Commander::arm_disarm(Timestamp t, const mavlink::CommandLong& c,
                                     const Preflight& pre) {
  const bool forced = c.param2 == mavlink::kForceArmDisarm;
  if (c.param1 == 1.0f) {
    if (armed_) return {MavResult::kAccepted, "already armed"};
    if (!pre.ok && !forced) return {MavResult::kDenied, "arming refused: " + pre.reason};
    if (px4() && mode_ == FlightMode::kOffboard && !stream_alive(t)) {
      return {MavResult::kDenied, "arming refused: no offboard setpoint stream"};
    }
    armed_ = true;
    landed_since_.reset();
    land_complete_ = true;
    gcs_failsafe_ = false;
    say(t, 6, std::string("armed in ") + name(mode_));
    return {MavResult::kAccepted, "armed"};
  }
  if (c.param1 == 0.0f) {
    if (!armed_) return {MavResult::kAccepted, "already disarmed"};
    if (!on_ground() && !forced) return {MavResult::kDenied, "disarming refused: not landed"};
    disarm(t, forced && !on_ground() ? "disarmed in the air (forced)" : "disarmed");
    return {MavResult::kAccepted, "disarmed"};
  }
  return {MavResult::kDenied, "param1 must be 1 (arm) or 0 (disarm)"};
}

CommandOutcome Commander::set_mode(Timestamp t, const mavlink::CommandLong& c,
                                   const Preflight& pre) {
  const auto wanted = mavlink::requested_mode(p_.autopilot, c.param1, c.param2, c.param3);
  if (!wanted) {
    return {MavResult::kUnsupported,
            px4() ? "only custom (PX4) modes known here are supported"
                  : "only custom (ArduCopter) modes known here are supported"};
  }
  if (*wanted == FlightMode::kOffboard && px4() && !stream_alive(t)) {
    return {MavResult::kDenied, "OFFBOARD refused: setpoints must stream first"};
  }
  if (*wanted == FlightMode::kOffboard && !px4() && !pre.ok) {
    return {MavResult::kDenied, "GUIDED refused: " + pre.reason};
  }
  change_mode(t, *wanted);
  return {MavResult::kAccepted, name(mode_)};
}

// ArduCopter's user takeoff (Mode::do_user_takeoff): GUIDED, armed, on the
// ground, and an altitude above home to climb to.
CommandOutcome Commander::take_off(Timestamp t, const mavlink::CommandLong& c) {
  if (mode_ != FlightMode::kOffboard) return {MavResult::kFailed, "takeoff refused: not in GUIDED"};
  if (!armed_) return {MavResult::kFailed, "takeoff refused: not armed"};
  if (!land_complete_) return {MavResult::kFailed, "takeoff refused: already flying"};
  if (!std::isfinite(c.param7) || c.param7 <= 0.0f || c.param7 > 1000.0f)
    return {MavResult::kDenied, "takeoff refused: param7 must be an altitude above home in m"};
  takeoff_ = Takeoff{t, c.param7};
  land_complete_ = false;
  left_ground_ = false;
  airborne_since_.reset();
  char text[48];
  std::snprintf(text, sizeof text, "takeoff to %.1f m", static_cast<double>(c.param7));
  say(t, 6, text);
  return {MavResult::kAccepted, "taking off"};
}

void Commander::change_mode(Timestamp t, FlightMode m) {
  if (m == mode_) return;
  say(t, 6, std::string("mode ") + name(mode_) + " -> " + name(m));
  mode_ = m;
  takeoff_.reset();  // a takeoff is GUIDED's
}

void Commander::disarm(Timestamp t, const char* text) {
  armed_ = false;
  landed_since_.reset();
  land_complete_ = true;
  takeoff_.reset();
  say(t, 6, text);
}

void Commander::offboard_loss(Timestamp t) {
  if (mode_ != FlightMode::kOffboard) return;
  if (last_setpoint_ && (t - *last_setpoint_).seconds() <= p_.offboard_loss_timeout_s) return;
  mode_ = p_.offboard_loss_action;
  say(t, 4, std::string("offboard lost: failsafe ") + name(mode_));
}

// FS_GCS_ENABLE: the companion (or ground station) silent while armed.
void Commander::gcs_failsafe(Timestamp t) {
  if (!heartbeat_heard_ || !armed_) return;
  const bool silent = (t - *heartbeat_heard_).seconds() > p_.gcs_failsafe_timeout_s;
  if (!silent) {
    gcs_failsafe_ = false;
    return;
  }
  if (gcs_failsafe_) return;
  gcs_failsafe_ = true;
  if (land_complete_) {
    disarm(t, "GCS failsafe: disarmed on the ground");
    return;
  }
  say(t, 4, std::string("GCS failsafe: ") + name(p_.gcs_failsafe_action));
  mode_ = p_.gcs_failsafe_action;
  takeoff_.reset();
}

// ArduCopter's land_complete: set again once the detector, having said
// "in the air" for airborne_confirm_s since the takeoff, sees it down.
void Commander::track_ground(Timestamp t, bool landed) {
  if (!armed_ || land_complete_) return;
  if (!landed) {
    if (!airborne_since_) airborne_since_ = t;
    if ((t - *airborne_since_).seconds() >= p_.airborne_confirm_s) left_ground_ = true;
    return;
  }
  airborne_since_.reset();
  if (left_ground_) {
    land_complete_ = true;
    takeoff_.reset();
  }
}

void Commander::update(Timestamp t, bool landed) {
  landed_ = landed;
  if (px4()) {
    offboard_loss(t);
  } else {
    track_ground(t, landed);
    gcs_failsafe(t);
  }
  if (!armed_ || !on_ground()) {
    landed_since_.reset();
    return;
  }
  if (!landed_since_) landed_since_ = t;
  if ((t - *landed_since_).seconds() >= p_.disarm_after_land_s) disarm(t, "landed: disarmed");
}

mavlink::Heartbeat Commander::heartbeat() const {
  mavlink::Heartbeat h;
  h.type = mavlink::kTypeQuadrotor;
  h.autopilot = mavlink::mav_autopilot(p_.autopilot);
  const bool guided = px4() || mode_ == FlightMode::kOffboard;
  h.base_mode = mavlink::kModeFlagCustomModeEnabled | mavlink::kModeFlagStabilizeEnabled |
                (guided ? mavlink::kModeFlagGuidedEnabled : 0) |
                (armed_ ? mavlink::kModeFlagSafetyArmed : 0);
  h.custom_mode = mavlink::custom_mode(p_.autopilot, mode_);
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
