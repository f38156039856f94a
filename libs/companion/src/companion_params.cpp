#include "aerie/companion/companion_params.hpp"

namespace aerie::companion {

using params::Bounds;

CompanionParams CompanionParams::read(const params::Reader& s) {
  CompanionParams p;
  p.autopilot = s.choice("autopilot", {"px4", "ardupilot"}) == "px4"
                    ? mavlink::Autopilot::kPx4
                    : mavlink::Autopilot::kArduPilot;
  p.autopilot_system_id = static_cast<uint8_t>(s.integer("system_id", Bounds::closed(1, 255)));
  p.autopilot_component_id =
      static_cast<uint8_t>(s.integer("component_id", Bounds::closed(1, 255)));
  p.own_component_id = static_cast<uint8_t>(s.integer("own_component_id", Bounds::closed(1, 255)));
  p.heartbeat_hz = s.number("heartbeat_hz", Bounds::closed(0.2, 50.0));
  p.connect_timeout_s = s.number("connect_timeout_s", Bounds::closed(1.0, 86400.0));
  p.link_timeout_s = s.number("link_timeout_s", Bounds::closed(1.0, 3600.0));
  p.estimate_timeout_s = s.number("estimate_timeout_s", Bounds::closed(0.05, 10.0));
  p.camera_timeout_s = s.number("camera_timeout_s", Bounds::closed(0.1, 600.0));
  p.arm_timeout_s = s.number("arm_timeout_s", Bounds::closed(1.0, 600.0));
  p.ask_rates = s.boolean("ask_rates");
  // The estimate must come faster than estimate_timeout_s lets it age.
  p.state_rate_hz = s.number("state_rate_hz", Bounds::closed(5.0, 400.0));
  p.status_rate_hz = s.number("status_rate_hz", Bounds::closed(0.2, 50.0));
  OffboardParams& o = p.offboard;
  // PX4 leaves OFFBOARD below 2 Hz of setpoints (COM_OF_LOSS_T 1 s by default).
  o.setpoint_rate_hz = s.number("setpoint_rate_hz", Bounds::closed(2.0, 100.0));
  o.stream_before_offboard_s = s.number("stream_before_offboard_s", Bounds::closed(1.0, 30.0));
  o.retry_after_refusal_s = s.number("retry_after_refusal_s", Bounds::closed(0.1, 600.0));
  o.confirm_timeout_s = s.number("confirm_timeout_s", Bounds::closed(0.5, 60.0));
  o.takeoff_altitude_m = s.number("takeoff_altitude_m", Bounds::closed(0.2, 100.0));
  const params::Reader c = s.section("commands");
  o.commands.retry_s = c.number("retry_s", Bounds::closed(0.05, 60.0));
  o.commands.max_attempts = static_cast<int>(c.integer("max_attempts", Bounds::closed(1, 20)));
  o.commands.in_progress_timeout_s = c.number("in_progress_timeout_s", Bounds::closed(0.1, 600.0));
  c.finish();
  if (p.arm_timeout_s <= o.stream_before_offboard_s)
    s.fail("arm_timeout_s", "must be longer than stream_before_offboard_s (" +
                                std::to_string(o.stream_before_offboard_s) +
                                " s): the stream runs before the autopilot is asked to arm");
  s.finish();
  return p;
}

}  // namespace aerie::companion
