#include "aerie/runtime/run_stop.hpp"

namespace aerie::runtime {

using autonomy::MasterState;

const char* to_string(RunStop s) {
  switch (s) {
    case RunStop::kGoOn:
      return "go_on";
    case RunStop::kCrash:
      return "crash";
    case RunStop::kSettled:
      return "settled";
    case RunStop::kOver:
      return "over";
  }
  return "?";
}

RunStop RunStopRule::update(Timestamp t, MasterState s, bool resting, bool crashed) {
  const double now = t.seconds();
  const bool terminal =
      s == MasterState::kDone || s == MasterState::kGrounded || s == MasterState::kLandedAway;
  if (terminal && !terminal_seen_) {
    terminal_seen_ = true;
    terminal_since_s_ = now;
  }
  if (crashed) return RunStop::kCrash;
  if (terminal && (resting || now - terminal_since_s_ > p_.settle_s)) return RunStop::kSettled;
  // A flight in the air at the end is flown to its end, not cut.
  const bool airborne = autonomy::MasterStateMachine::airborne(s);
  if (now >= p_.duration_s && (!airborne || now >= p_.duration_s + p_.finish_flight_s))
    return RunStop::kOver;
  return RunStop::kGoOn;
}

}  // namespace aerie::runtime
