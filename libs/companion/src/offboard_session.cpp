#include "aerie/companion/offboard_session.hpp"

#include "aerie/mavlink/local_ned.hpp"

namespace aerie::companion {

namespace ml = mavlink;
using ml::CommandState;
using ml::MavCmd;

const char* to_string(OffboardPhase p) {
  switch (p) {
    case OffboardPhase::kIdle:
      return "idle";
    case OffboardPhase::kStreaming:
      return "streaming";
    case OffboardPhase::kSwitching:
      return "switching mode";
    case OffboardPhase::kArming:
      return "arming";
    case OffboardPhase::kTakingOff:
      return "taking off";
    case OffboardPhase::kEngaged:
      return "engaged";
    case OffboardPhase::kRefused:
      return "refused";
    case OffboardPhase::kEnded:
      return "ended";
  }
  return "?";
}

OffboardSession::OffboardSession(OffboardParams p, ml::Autopilot firmware, ml::Endpoint self,
                                 ml::Endpoint autopilot)
    : p_(p), firmware_(firmware), self_(self), autopilot_(autopilot), commands_(p.commands, self) {}

void OffboardSession::submit(Timestamp now, MavCmd cmd, float p1, float p2, float p3, float p7) {
  ml::CommandLong c;
  c.target_system = autopilot_.system_id;
  c.target_component = autopilot_.component_id;
  c.command = static_cast<uint16_t>(cmd);
  c.param1 = p1, c.param2 = p2, c.param3 = p3, c.param7 = p7;
  (void)commands_.submit(now, c);  // one of each in flight: a repeat waits for the first
}

void OffboardSession::ask_mode(Timestamp now, ml::FlightMode m) {
  const ml::SetModeParams p = ml::set_mode_params(firmware_, m);
  submit(now, MavCmd::kDoSetMode, p.base, p.custom, p.sub);
}

void OffboardSession::engage(Timestamp now) {
  to(OffboardPhase::kStreaming, now);
  why_.clear();
}

void OffboardSession::land(Timestamp now) {
  ask_mode(now, ml::FlightMode::kLand);
  if (phase_ != OffboardPhase::kEnded) phase_ = OffboardPhase::kIdle;
}

void OffboardSession::disarm(Timestamp now, bool force) {
  submit(now, MavCmd::kComponentArmDisarm, 0.0f,
         force ? static_cast<float>(ml::kForceArmDisarm) : 0.0f);
  if (phase_ != OffboardPhase::kEnded) phase_ = OffboardPhase::kIdle;
}

std::optional<CommandState> OffboardSession::answer(MavCmd cmd) const {
  const auto s = commands_.status(static_cast<uint16_t>(cmd));
  return s ? std::optional(s->state) : std::nullopt;
}

void OffboardSession::refused(Timestamp now, MavCmd cmd, const char* what,
                              const AutopilotView& view) {
  const auto s = commands_.status(static_cast<uint16_t>(cmd));
  if (!s || s->state == CommandState::kAccepted) {
    why_ = std::string(what) + " accepted, but the autopilot's heartbeat never showed it";
  } else if (s->state == CommandState::kTimedOut) {
    why_ = std::string(what) + " had no answer";
  } else {
    why_ = std::string(what) + " refused (" + ml::to_string(s->result) + ")";
  }
  if (!view.texts.empty()) why_ += ": " + view.texts.back();
  to(OffboardPhase::kRefused, now);
}

bool OffboardSession::confirmed(Timestamp now, MavCmd cmd, const char* what, bool shown,
                                const AutopilotView& view) {
  const auto a = answer(cmd);
  // Its heartbeat confirms an accepted command, or it did not happen.
  const bool unshown = a == CommandState::kAccepted && !shown &&
                       (now - phase_since_).seconds() > p_.confirm_timeout_s;
  if (a == CommandState::kRefused || a == CommandState::kTimedOut || unshown) {
    refused(now, cmd, what, view);
    return false;
  }
  return a == CommandState::kAccepted && shown;
}

void OffboardSession::to(OffboardPhase p, Timestamp now) {
  phase_ = p;
  phase_since_ = now;
}

void OffboardSession::advance(Timestamp now, const AutopilotView& view) {
  const double in_phase_s = (now - phase_since_).seconds();
  const bool offboard = view.mode == ml::FlightMode::kOffboard;  // or GUIDED
  switch (phase_) {
    case OffboardPhase::kIdle:
    case OffboardPhase::kEnded:
      return;
    case OffboardPhase::kRefused:
      if (in_phase_s >= p_.retry_after_refusal_s) engage(now);
      return;
    case OffboardPhase::kStreaming: {
      const bool proven =
          streaming_since_ && (now - *streaming_since_).seconds() >= p_.stream_before_offboard_s;
      if (!proven) return;
      ask_mode(now, ml::FlightMode::kOffboard);
      to(OffboardPhase::kSwitching, now);
      return;
    }
    case OffboardPhase::kSwitching:
      if (!confirmed(now, MavCmd::kDoSetMode, name(ml::FlightMode::kOffboard), offboard, view))
        return;
      submit(now, MavCmd::kComponentArmDisarm, 1.0f);
      to(OffboardPhase::kArming, now);
      return;
    case OffboardPhase::kArming: {
      if (!confirmed(now, MavCmd::kComponentArmDisarm, "arming", view.armed && offboard, view))
        return;
      // Armed in GUIDED on the ground, ArduCopter waits to be told to take off.
      const bool takeoff = firmware_ == ml::Autopilot::kArduPilot && view.landed != false;
      if (takeoff) {
        submit(now, MavCmd::kNavTakeoff, 0, 0, 0, static_cast<float>(p_.takeoff_altitude_m));
        to(OffboardPhase::kTakingOff, now);
      } else {
        to(OffboardPhase::kEngaged, now);
      }
      return;
    }
    case OffboardPhase::kTakingOff:
      // The answer is the confirmation: the climb's setpoints take over at once.
      if (confirmed(now, MavCmd::kNavTakeoff, "the takeoff", true, view))
        to(OffboardPhase::kEngaged, now);
      return;
    case OffboardPhase::kEngaged:
      if (!view.armed || !offboard) {
        why_ = !view.armed ? "the autopilot disarmed"
                           : std::string("the autopilot left ") + name(ml::FlightMode::kOffboard) +
                                 " for " + (view.mode ? name(*view.mode) : "a mode not known here");
        if (!view.texts.empty()) why_ += ": " + view.texts.back();
        to(OffboardPhase::kEnded, now);
      }
      return;
  }
}

std::vector<ml::Message> OffboardSession::step(Timestamp now, const AutopilotView& view) {
  std::vector<ml::Message> out;
  if (reference_) {
    if (!streaming_since_) streaming_since_ = now;
    if (now >= next_setpoint_) {
      const uint32_t ms = static_cast<uint32_t>(std::max<int64_t>(0, now.ns() / 1'000'000));
      out.emplace_back(ml::setpoint_of(*reference_, ms, autopilot_));
      next_setpoint_ = now + Duration::period_of(p_.setpoint_rate_hz);
    }
  } else {
    streaming_since_.reset();
  }
  advance(now, view);
  for (const ml::CommandLong& c : commands_.due(now)) out.emplace_back(c);
  return out;
}

}  // namespace aerie::companion
