#include "aerie/runtime/offboard_control.hpp"

#include "aerie/geometry/rotation.hpp"

namespace aerie::runtime {

OffboardControl::OffboardControl(companion::OffboardParams p, mavlink::Autopilot firmware,
                                 mavlink::Endpoint self, mavlink::Endpoint autopilot,
                                 const companion::AutopilotView& view)
    : session_(p, firmware, self, autopilot), view_(view) {}

void OffboardControl::arm(Timestamp t) {
  idle_ = false;
  emergency_ = false;
  disarm_asked_.reset();
  land_asked_.reset();
  session_.engage(t);
}

void OffboardControl::disarm() {
  idle_ = false;
  // Disarmed already, and no arming asked for: there is nothing to ask.
  if (!view_.armed && session_.phase() != companion::OffboardPhase::kArming) {
    session_.cancel();
    return;
  }
  disarm_asked_ = now_;
  session_.disarm(now_);
}

void OffboardControl::engage_emergency_landing(Timestamp t, double) {
  emergency_ = true;
  land_asked_ = t;
  session_.land(t);  // the autopilot lands where it is, on its own estimate
}

void OffboardControl::follow(Timestamp t, const msgs::TrajectoryPoint& reference) {
  now_ = t;
  if (emergency_) return;
  // The autopilot has taken over: nothing is streamed it could take for ours.
  if (session_.phase() == companion::OffboardPhase::kEnded) {
    session_.stop_streaming();
    return;
  }
  if (session_.phase() == companion::OffboardPhase::kEngaged) {
    session_.set_reference(reference);
    return;
  }
  // Until the autopilot flies the stream, the stream says "stay where you
  // are": the first setpoint it flies is where it already is.
  msgs::TrajectoryPoint here;
  here.t = t;
  here.p_WB = view_.estimate.p_WB;
  here.yaw = geometry::yaw_of(view_.estimate.q_WB);
  if (view_.estimate.valid) session_.set_reference(here);
}

ControlStatus OffboardControl::status() const {
  ControlStatus s;
  // Armed as the autopilot says; between the ask and its heartbeat, as asked.
  s.armed = view_.armed && !disarm_asked_;
  s.idle = idle_ ||
           (view_.armed && session_.phase() != companion::OffboardPhase::kEngaged && !emergency_);
  s.emergency = emergency_ && view_.armed;
  // The session ended by the autopilot (a mode of its own, or a disarm)
  // with the vehicle armed or in the air: it flies on its own. Disarmed on
  // the ground is a landing the autopilot finished first.
  if (session_.phase() == companion::OffboardPhase::kEnded &&
      (view_.armed || view_.landed == false))
    s.taken_over = session_.why();
  // The autopilot's thrust is its own: the pilot's landing detection goes
  // by height and speed alone (a thrust at hover never reads as "stopped
  // with low thrust").
  s.thrust_mps2 = s.hover_thrust_mps2;
  return s;
}

std::vector<mavlink::Message> OffboardControl::take_messages(Timestamp t) {
  now_ = t;
  std::vector<mavlink::Message> out = session_.step(t, view_);
  // The disarm done (its heartbeat says so), or refused: armed is again
  // what the autopilot says.
  const auto answer =
      session_.commands().status(static_cast<uint16_t>(mavlink::MavCmd::kComponentArmDisarm));
  const bool refused = answer && (answer->state == mavlink::CommandState::kRefused ||
                                  answer->state == mavlink::CommandState::kTimedOut);
  if (disarm_asked_ && (!view_.armed || refused)) disarm_asked_.reset();
  return out;
}

}  // namespace aerie::runtime
