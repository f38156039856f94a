#pragma once
/// Companion mode's flight control (docs/architecture.md, "Two ways to
/// fly"): the autopilot beside the companion computer flies the flight
/// stack's reference, streamed to it as setpoints under PX4's OFFBOARD or
/// ArduCopter's GUIDED rules (companion::OffboardSession). Arming is the offboard entry
/// sequence; the emergency landing is the autopilot's LAND mode; what the
/// pilot is told comes from the autopilot's own reports
/// (companion::AutopilotView). No motor is commanded from here.
///
/// Until the autopilot is engaged (armed in OFFBOARD, or taken off in
/// GUIDED), the stream holds the vehicle where it is; from then on it is the
/// flight stack's reference.
///
/// A pure class: `take_messages` returns what to send at each step, and
/// whoever owns the link sends them and feeds the answers back.

#include <vector>

#include "aerie/companion/autopilot_view.hpp"
#include "aerie/companion/offboard_session.hpp"
#include "aerie/runtime/flight_control.hpp"

namespace aerie::runtime {

class OffboardControl final : public FlightControl {
 public:
  /// `firmware`: PX4 (OFFBOARD) or ArduPilot (GUIDED); `view` (the
  /// telemetry reader's) outlives the control.
  OffboardControl(companion::OffboardParams p, mavlink::Autopilot firmware, mavlink::Endpoint self,
                  mavlink::Endpoint autopilot, const companion::AutopilotView& view);

  /// On the ground before the climb: the stream begins, nothing is armed
  /// yet (PX4 spins the motors up when it arms).
  void arm_idle() override { idle_ = true; }
  void arm(Timestamp t) override;
  void disarm() override;
  void engage_emergency_landing(Timestamp t, double ground_z_m) override;
  void follow(Timestamp t, const msgs::TrajectoryPoint& reference) override;
  [[nodiscard]] ControlStatus status() const override;
  [[nodiscard]] const msgs::StateEstimate& state() const override { return view_.estimate; }

  /// The messages due at `t` (setpoints, commands).
  [[nodiscard]] std::vector<mavlink::Message> take_messages(Timestamp t);
  [[nodiscard]] companion::OffboardSession& session() { return session_; }

 private:
  companion::OffboardSession session_;
  const companion::AutopilotView& view_;
  std::optional<Timestamp> disarm_asked_, land_asked_;
  bool idle_ = false, emergency_ = false;
  Timestamp now_;
};

}  // namespace aerie::runtime
