// The autopilot fixture's commander as scripted time-stepped scenarios, in
// the manner of PX4's own failsafe tests: a script of setpoints and
// commands against time, and what the commander must say at each step.

#include "aerie/autopilot/commander.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ap = aerie::autopilot;
namespace ml = aerie::mavlink;
using aerie::Timestamp;

namespace {

Timestamp at(double s) {
  return Timestamp::from_seconds(s);
}

ml::CommandLong arm(float on, float force = 0.0f) {
  ml::CommandLong c;
  c.command = static_cast<uint16_t>(ml::MavCmd::kComponentArmDisarm);
  c.param1 = on;
  c.param2 = force;
  return c;
}

ml::CommandLong set_mode(ml::FlightMode m) {
  ml::CommandLong c;
  c.command = static_cast<uint16_t>(ml::MavCmd::kDoSetMode);
  const uint32_t custom = ml::custom_mode(ml::Autopilot::kPx4, m);
  c.param1 = ml::kModeFlagCustomModeEnabled;
  c.param2 = static_cast<float>((custom >> 16) & 0xFF);
  c.param3 = static_cast<float>((custom >> 24) & 0xFF);
  return c;
}

const ap::Preflight kReady{true, ""};
const ap::Preflight kNotReady{false, "the estimator is not ready"};

ml::CommandLong copter_mode(ml::FlightMode m) {
  const ml::SetModeParams p = ml::set_mode_params(ml::Autopilot::kArduPilot, m);
  ml::CommandLong c;
  c.command = static_cast<uint16_t>(ml::MavCmd::kDoSetMode);
  c.param1 = p.base;
  c.param2 = p.custom;
  return c;
}

ml::CommandLong take_off(float altitude_m) {
  ml::CommandLong c;
  c.command = static_cast<uint16_t>(ml::MavCmd::kNavTakeoff);
  c.param7 = altitude_m;
  return c;
}

ap::CommanderParams ardupilot() {
  ap::CommanderParams p;
  p.autopilot = ml::Autopilot::kArduPilot;
  return p;
}

// The commander updated at 50 Hz from `from_s` to `to_s`, the land
// detector saying `landed`, the companion's heartbeat at 1 Hz if `beating`.
void fly(ap::Commander& c, double from_s, double to_s, bool landed, bool beating) {
  for (double t = from_s; t <= to_s + 1e-9; t += 0.02) {
    if (beating && std::fmod(t + 1e-9, 1.0) < 0.02) c.heartbeat_received(at(t));
    c.update(at(t), landed);
  }
}

// Setpoints at `rate_hz` from `from_s` to `to_s`, the commander updated at
// 50 Hz in between (in the air unless `landed`).
void stream(ap::Commander& c, double from_s, double to_s, double rate_hz, bool landed = false) {
  double next = from_s;
  for (double t = from_s; t <= to_s + 1e-9; t += 0.02) {
    if (rate_hz > 0.0 && t + 1e-9 >= next) {
      c.setpoint_received(at(t));
      next += 1.0 / rate_hz;
    }
    c.update(at(t), landed);
  }
}

}  // namespace

TEST(Commander, TheModeTravelsInTheHeartbeatAsPx4EncodesIt) {
  for (ml::Autopilot a : {ml::Autopilot::kPx4, ml::Autopilot::kArduPilot}) {
    for (ml::FlightMode m : ml::kFlightModes) {
      EXPECT_EQ(ml::flight_mode_of(a, ml::custom_mode(a, m)), m) << ml::mode_name(a, m);
      const ml::SetModeParams p = ml::set_mode_params(a, m);
      EXPECT_EQ(ml::requested_mode(a, p.base, p.custom, p.sub), m) << ml::mode_name(a, m);
    }
  }
  EXPECT_EQ(ml::custom_mode(ml::Autopilot::kPx4, ml::FlightMode::kOffboard), 6u << 16);
  EXPECT_EQ(ml::custom_mode(ml::Autopilot::kPx4, ml::FlightMode::kLand), (4u << 16) | (6u << 24));
  EXPECT_FALSE(ml::flight_mode_of(ml::Autopilot::kPx4, 5u << 16).has_value())
      << "ACRO is not one of ours";
  // ArduCopter numbers its modes (COPTER_MODE): GUIDED 4, LAND 9, RTL 6.
  EXPECT_EQ(ml::custom_mode(ml::Autopilot::kArduPilot, ml::FlightMode::kOffboard), 4u);
  EXPECT_EQ(ml::custom_mode(ml::Autopilot::kArduPilot, ml::FlightMode::kLand), 9u);
  EXPECT_EQ(ml::custom_mode(ml::Autopilot::kArduPilot, ml::FlightMode::kReturn), 6u);
  EXPECT_FALSE(ml::flight_mode_of(ml::Autopilot::kArduPilot, 0u).has_value())
      << "STABILIZE is not one of ours";
  EXPECT_EQ(ml::set_mode_params(ml::Autopilot::kArduPilot, ml::FlightMode::kOffboard).custom, 4.0f);
  EXPECT_FALSE(ml::requested_mode(ml::Autopilot::kArduPilot, 1.0f, 4.5f, 0.0f).has_value())
      << "a mode number is a whole number";

  ap::Commander c(ap::CommanderParams{});
  ml::Heartbeat h = c.heartbeat();
  EXPECT_EQ(h.autopilot, ml::kAutopilotPx4);
  EXPECT_EQ(h.base_mode & ml::kModeFlagSafetyArmed, 0);
  EXPECT_EQ(h.system_status, static_cast<uint8_t>(ml::MavState::kStandby));
  ASSERT_EQ(c.command(at(0), arm(1), kReady).result, ml::MavResult::kAccepted);
  h = c.heartbeat();
  EXPECT_NE(h.base_mode & ml::kModeFlagSafetyArmed, 0);
  EXPECT_EQ(h.system_status, static_cast<uint8_t>(ml::MavState::kActive));
}

TEST(Commander, OffboardNeedsASetpointStreamBeforeTheSwitch) {
  ap::Commander c(ap::CommanderParams{});
  // No stream: refused with the reason.
  auto r = c.command(at(0), set_mode(ml::FlightMode::kOffboard), kReady);
  EXPECT_EQ(r.result, ml::MavResult::kDenied);
  EXPECT_NE(r.reason.find("stream"), std::string::npos) << r.reason;
  // Half a second of setpoints at 10 Hz: not yet (PX4 wants more than a second).
  stream(c, 0.0, 0.5, 10.0);
  EXPECT_EQ(c.command(at(0.5), set_mode(ml::FlightMode::kOffboard), kReady).result,
            ml::MavResult::kDenied);
  stream(c, 0.52, 1.2, 10.0);
  EXPECT_EQ(c.command(at(1.2), set_mode(ml::FlightMode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  EXPECT_EQ(c.mode(), ml::FlightMode::kOffboard);
}

TEST(Commander, AStreamSlowerThanTwoHertzIsNoStream) {
  ap::Commander c(ap::CommanderParams{});
  stream(c, 0.0, 3.0, 1.5);  // gaps of 0.67 s
  EXPECT_FALSE(c.stream_alive(at(3.0)));
  EXPECT_EQ(c.command(at(3.0), set_mode(ml::FlightMode::kOffboard), kReady).result,
            ml::MavResult::kDenied);
  stream(c, 3.02, 5.0, 2.5);
  EXPECT_TRUE(c.stream_alive(at(5.0)));
}

TEST(Commander, TheStreamStoppingInOffboardIsTheFailsafeAfterItsTimeout) {
  ap::CommanderParams p;
  p.offboard_loss_action = ml::FlightMode::kLand;
  ap::Commander c(p);
  stream(c, 0.0, 1.5, 20.0);
  ASSERT_EQ(c.command(at(1.5), arm(1), kReady).result, ml::MavResult::kAccepted);
  ASSERT_EQ(c.command(at(1.5), set_mode(ml::FlightMode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  (void)c.take_events();
  stream(c, 1.52, 10.0, 20.0);
  EXPECT_EQ(c.mode(), ml::FlightMode::kOffboard);
  // The companion computer dies at 10 s: still OFFBOARD within the
  // timeout, AUTO.LAND after it.
  stream(c, 10.02, 10.9, 0.0);
  EXPECT_EQ(c.mode(), ml::FlightMode::kOffboard);
  stream(c, 10.92, 11.2, 0.0);
  EXPECT_EQ(c.mode(), ml::FlightMode::kLand);
  EXPECT_TRUE(c.armed()) << "the failsafe lands, it does not drop the vehicle";
  const auto events = c.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].severity, 4);
  EXPECT_NE(events[0].text.find("offboard lost"), std::string::npos) << events[0].text;
  EXPECT_NEAR(events[0].t.seconds(), 11.02, 0.03);
  // Setpoints that come back do not take the vehicle back by themselves.
  stream(c, 11.22, 13.0, 20.0);
  EXPECT_EQ(c.mode(), ml::FlightMode::kLand);
}

TEST(Commander, ArmingFollowsThePreflightChecksAndTheMode) {
  ap::Commander c(ap::CommanderParams{});
  auto r = c.command(at(0), arm(1), ap::Preflight{false, "no position estimate"});
  EXPECT_EQ(r.result, ml::MavResult::kDenied);
  EXPECT_NE(r.reason.find("no position estimate"), std::string::npos) << r.reason;
  EXPECT_FALSE(c.armed());
  // In OFFBOARD, entered with a stream on the ground, whose setpoints have
  // paused for 0.7 s (no stream any more, not yet the loss): no arming.
  stream(c, 0.0, 1.5, 10.0, true);
  ASSERT_EQ(c.command(at(1.5), set_mode(ml::FlightMode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  stream(c, 1.52, 2.2, 0.0, true);
  ASSERT_EQ(c.mode(), ml::FlightMode::kOffboard);
  r = c.command(at(2.2), arm(1), kReady);
  EXPECT_EQ(r.result, ml::MavResult::kDenied);
  EXPECT_NE(r.reason.find("offboard"), std::string::npos) << r.reason;
  // With the stream back, it arms.
  stream(c, 2.22, 3.5, 10.0, true);
  ASSERT_EQ(c.mode(), ml::FlightMode::kOffboard);
  EXPECT_EQ(c.command(at(3.5), arm(1), kReady).result, ml::MavResult::kAccepted);
}

TEST(Commander, DisarmingInTheAirOnlyWhenForcedAndAutomaticallyAfterLanding) {
  ap::Commander c(ap::CommanderParams{});
  ASSERT_EQ(c.command(at(0), arm(1), kReady).result, ml::MavResult::kAccepted);
  c.update(at(0.1), false);  // airborne
  EXPECT_EQ(c.command(at(0.2), arm(0), kReady).result, ml::MavResult::kDenied);
  EXPECT_TRUE(c.armed());
  EXPECT_EQ(c.command(at(0.3), arm(0, ml::kForceArmDisarm), kReady).result,
            ml::MavResult::kAccepted);
  EXPECT_FALSE(c.armed());

  ASSERT_EQ(c.command(at(1.0), arm(1), kReady).result, ml::MavResult::kAccepted);
  stream(c, 1.0, 5.0, 0.0, false);
  EXPECT_TRUE(c.armed());
  stream(c, 5.02, 6.9, 0.0, true);  // landed 1.9 s
  EXPECT_TRUE(c.armed());
  stream(c, 6.92, 7.2, 0.0, true);
  EXPECT_FALSE(c.armed()) << "COM_DISARM_LAND: 2 s after landing";
}

TEST(Commander, UnknownCommandsAndModesAreAnsweredNotGuessed) {
  ap::Commander c(ap::CommanderParams{});
  ml::CommandLong takeoff;
  takeoff.command = 22;  // MAV_CMD_NAV_TAKEOFF
  EXPECT_EQ(c.command(at(0), takeoff, kReady).result, ml::MavResult::kUnsupported);
  ml::CommandLong acro = set_mode(ml::FlightMode::kPosition);
  acro.param2 = 5.0f;
  EXPECT_EQ(c.command(at(0), acro, kReady).result, ml::MavResult::kUnsupported);
  ml::CommandLong nan_mode = set_mode(ml::FlightMode::kPosition);
  nan_mode.param2 = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(c.command(at(0), nan_mode, kReady).result, ml::MavResult::kUnsupported);
  ml::CommandLong base_only = set_mode(ml::FlightMode::kHold);
  base_only.param1 = 0.0f;
  EXPECT_EQ(c.command(at(0), base_only, kReady).result, ml::MavResult::kUnsupported);
  EXPECT_EQ(c.command(at(0), arm(0.5f), kReady).result, ml::MavResult::kDenied);
  EXPECT_EQ(c.mode(), ml::FlightMode::kPosition);
  EXPECT_FALSE(c.armed());
}

TEST(Commander, ParametersAreReadStrictly) {
  const auto r = aerie::params::Reader::from_string(
      "autopilot: px4\noffboard_stream_s: 1.0\noffboard_min_rate_hz: 2.0\n"
      "offboard_loss_timeout_s: 1.0\noffboard_loss_action: land\ngcs_failsafe_timeout_s: 5.0\n"
      "gcs_failsafe_action: land\ndisarm_after_land_s: 2.0\nairborne_confirm_s: 1.0\n",
      "autopilot.yaml");
  EXPECT_TRUE(ap::CommanderParams::read(r) == ap::CommanderParams{})
      << "the defaults are PX4's: COM_OF_LOSS_T 1 s, COM_DISARM_LAND 2 s";
  const auto bad = aerie::params::Reader::from_string(
      "autopilot: px4\noffboard_stream_s: 1.0\noffboard_min_rate_hz: 2.0\n"
      "offboard_loss_timeout_s: 1.0\noffboard_loss_action: crash\ngcs_failsafe_timeout_s: 5.0\n"
      "gcs_failsafe_action: land\ndisarm_after_land_s: 2.0\nairborne_confirm_s: 1.0\n",
      "autopilot.yaml");
  try {
    (void)ap::CommanderParams::read(bad);
    FAIL() << "an unknown action was accepted";
  } catch (const aerie::params::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("offboard_loss_action"), std::string::npos) << e.what();
  }
}

// ArduCopter's GUIDED (ardupilot.org, "Copter Commands in Guided Mode"): no
// stream before the switch, only a position estimate; armed, it stays on the
// ground until MAV_CMD_NAV_TAKEOFF; it is flying until its land detector,
// having seen it leave the ground, sees it down again.
TEST(Commander, ArduCoptersGuidedNeedsNoStreamButATakeoffToLeaveTheGround) {
  ap::Commander c(ardupilot());
  ml::Heartbeat h = c.heartbeat();
  EXPECT_EQ(h.autopilot, ml::kAutopilotArduPilot);
  EXPECT_EQ(h.custom_mode, 5u) << "LOITER until told otherwise";
  auto r = c.command(at(0), copter_mode(ml::FlightMode::kOffboard), kNotReady);
  EXPECT_EQ(r.result, ml::MavResult::kDenied);
  EXPECT_EQ(r.reason, "GUIDED refused: the estimator is not ready");
  r = c.command(at(0.1), copter_mode(ml::FlightMode::kOffboard), kReady);
  ASSERT_EQ(r.result, ml::MavResult::kAccepted) << "no setpoint has streamed: " << r.reason;
  h = c.heartbeat();
  EXPECT_EQ(h.custom_mode, 4u) << "GUIDED";
  EXPECT_NE(h.base_mode & ml::kModeFlagGuidedEnabled, 0);

  r = c.command(at(0.2), take_off(2.0f), kReady);
  EXPECT_EQ(r.result, ml::MavResult::kFailed);
  EXPECT_EQ(r.reason, "takeoff refused: not armed");
  ASSERT_EQ(c.command(at(0.3), arm(1), kReady).result, ml::MavResult::kAccepted);
  fly(c, 0.3, 1.5, true, true);
  EXPECT_TRUE(c.armed()) << "armed on the ground, 1.2 s: not yet the disarm delay";
  EXPECT_TRUE(c.on_ground()) << "idle until the takeoff";
  EXPECT_EQ(c.command(at(1.5), take_off(std::numeric_limits<float>::quiet_NaN()), kReady).result,
            ml::MavResult::kDenied);
  r = c.command(at(1.6), take_off(2.0f), kReady);
  ASSERT_EQ(r.result, ml::MavResult::kAccepted) << r.reason;
  ASSERT_TRUE(c.takeoff());
  EXPECT_DOUBLE_EQ(c.takeoff()->altitude_m, 2.0);
  EXPECT_FALSE(c.on_ground());
  EXPECT_EQ(c.command(at(1.7), take_off(2.0f), kReady).reason, "takeoff refused: already flying");

  fly(c, 1.7, 2.2, false, true);  // the detector's word just after a reset, or noise
  fly(c, 2.2, 4.0, true, true);   // still on its feet while the motors spool up
  EXPECT_FALSE(c.on_ground()) << "a takeoff is not undone before the vehicle has left the ground";
  EXPECT_TRUE(c.armed());
  fly(c, 4.0, 20.0, false, true);
  EXPECT_EQ(c.command(at(20.0), arm(0), kReady).result, ml::MavResult::kDenied)
      << "no disarming in the air";
  fly(c, 20.0, 21.0, true, true);
  EXPECT_TRUE(c.on_ground()) << "down again";
  EXPECT_FALSE(c.takeoff());
  fly(c, 21.0, 23.5, true, true);
  EXPECT_FALSE(c.armed()) << "disarmed 2 s after landing";

  ASSERT_EQ(c.command(at(24.0), copter_mode(ml::FlightMode::kPosition), kReady).result,
            ml::MavResult::kAccepted);
  ASSERT_EQ(c.command(at(24.1), arm(1), kReady).result, ml::MavResult::kAccepted);
  EXPECT_EQ(c.command(at(24.2), take_off(2.0f), kReady).reason, "takeoff refused: not in GUIDED");
}

// FS_GCS_ENABLE (ardupilot.org, "Ground Control Station Failsafe"): the
// companion's heartbeat missing for FS_GCS_TIMEOUT, once one has been
// heard, lands the vehicle, or disarms it on the ground. PX4's rules know
// no such failsafe here.
TEST(Commander, TheCompanionsSilenceIsArduPilotsGcsFailsafe) {
  ap::Commander c(ardupilot());
  ASSERT_EQ(c.command(at(0), copter_mode(ml::FlightMode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  ASSERT_EQ(c.command(at(0), arm(1), kReady).result, ml::MavResult::kAccepted);
  ASSERT_EQ(c.command(at(0), take_off(3.0f), kReady).result, ml::MavResult::kAccepted);
  fly(c, 0.0, 20.0, false, false);
  EXPECT_EQ(c.mode(), ml::FlightMode::kOffboard) << "no heartbeat ever heard: no failsafe";
  fly(c, 20.0, 30.0, false, true);
  (void)c.take_events();
  fly(c, 30.02, 34.9, false, false);  // the last heartbeat at 30 s
  EXPECT_EQ(c.mode(), ml::FlightMode::kOffboard) << "FS_GCS_TIMEOUT is 5 s";
  fly(c, 34.92, 35.2, false, false);
  EXPECT_EQ(c.mode(), ml::FlightMode::kLand);
  const auto events = c.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().text, "GCS failsafe: LAND");
  EXPECT_EQ(events.front().severity, 4);
  fly(c, 35.2, 40.0, true, false);
  EXPECT_FALSE(c.armed()) << "landed: disarmed";

  // On the ground, armed, the companion falls silent: disarmed.
  ap::CommanderParams no_delay = ardupilot();
  no_delay.disarm_after_land_s = 60.0;  // so that only the failsafe disarms it
  ap::Commander g(no_delay);
  ASSERT_EQ(g.command(at(0), arm(1), kReady).result, ml::MavResult::kAccepted);
  g.heartbeat_received(at(0));
  fly(g, 0.0, 5.5, true, false);
  EXPECT_FALSE(g.armed());

  ap::Commander px4(ap::CommanderParams{});
  ASSERT_EQ(px4.command(at(0), arm(1), kReady).result, ml::MavResult::kAccepted);
  px4.heartbeat_received(at(0));
  fly(px4, 0.0, 10.0, false, false);
  EXPECT_TRUE(px4.armed());
  EXPECT_EQ(px4.mode(), ml::FlightMode::kPosition);
}
