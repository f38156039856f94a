// The autopilot fixture's commander as scripted time-stepped scenarios, in
// the manner of PX4's own failsafe tests: a script of setpoints and
// commands against time, and what the commander must say at each step.

#include "aerie/autopilot/commander.hpp"

#include <gtest/gtest.h>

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

ml::CommandLong set_mode(ml::Px4Mode m) {
  ml::CommandLong c;
  c.command = static_cast<uint16_t>(ml::MavCmd::kDoSetMode);
  const uint32_t custom = ml::px4_custom_mode(m);
  c.param1 = ml::kModeFlagCustomModeEnabled;
  c.param2 = static_cast<float>((custom >> 16) & 0xFF);
  c.param3 = static_cast<float>((custom >> 24) & 0xFF);
  return c;
}

const ap::Preflight kReady{true, ""};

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
  for (ml::Px4Mode m : {ml::Px4Mode::kPosition, ml::Px4Mode::kOffboard, ml::Px4Mode::kHold,
                        ml::Px4Mode::kLand, ml::Px4Mode::kReturn}) {
    EXPECT_EQ(ml::px4_mode_of(ml::px4_custom_mode(m)), m) << ml::to_string(m);
  }
  EXPECT_EQ(ml::px4_custom_mode(ml::Px4Mode::kOffboard), 6u << 16);
  EXPECT_EQ(ml::px4_custom_mode(ml::Px4Mode::kLand), (4u << 16) | (6u << 24));
  EXPECT_FALSE(ml::px4_mode_of(uint8_t{5}, uint8_t{0}).has_value()) << "ACRO is not one of ours";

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
  auto r = c.command(at(0), set_mode(ml::Px4Mode::kOffboard), kReady);
  EXPECT_EQ(r.result, ml::MavResult::kDenied);
  EXPECT_NE(r.reason.find("stream"), std::string::npos) << r.reason;
  // Half a second of setpoints at 10 Hz: not yet (PX4 wants more than a second).
  stream(c, 0.0, 0.5, 10.0);
  EXPECT_EQ(c.command(at(0.5), set_mode(ml::Px4Mode::kOffboard), kReady).result,
            ml::MavResult::kDenied);
  stream(c, 0.52, 1.2, 10.0);
  EXPECT_EQ(c.command(at(1.2), set_mode(ml::Px4Mode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  EXPECT_EQ(c.mode(), ml::Px4Mode::kOffboard);
}

TEST(Commander, AStreamSlowerThanTwoHertzIsNoStream) {
  ap::Commander c(ap::CommanderParams{});
  stream(c, 0.0, 3.0, 1.5);  // gaps of 0.67 s
  EXPECT_FALSE(c.stream_alive(at(3.0)));
  EXPECT_EQ(c.command(at(3.0), set_mode(ml::Px4Mode::kOffboard), kReady).result,
            ml::MavResult::kDenied);
  stream(c, 3.02, 5.0, 2.5);
  EXPECT_TRUE(c.stream_alive(at(5.0)));
}

TEST(Commander, TheStreamStoppingInOffboardIsTheFailsafeAfterItsTimeout) {
  ap::CommanderParams p;
  p.offboard_loss_action = ml::Px4Mode::kLand;
  ap::Commander c(p);
  stream(c, 0.0, 1.5, 20.0);
  ASSERT_EQ(c.command(at(1.5), arm(1), kReady).result, ml::MavResult::kAccepted);
  ASSERT_EQ(c.command(at(1.5), set_mode(ml::Px4Mode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  (void)c.take_events();
  stream(c, 1.52, 10.0, 20.0);
  EXPECT_EQ(c.mode(), ml::Px4Mode::kOffboard);
  // The companion computer dies at 10 s: still OFFBOARD within the
  // timeout, AUTO.LAND after it.
  stream(c, 10.02, 10.9, 0.0);
  EXPECT_EQ(c.mode(), ml::Px4Mode::kOffboard);
  stream(c, 10.92, 11.2, 0.0);
  EXPECT_EQ(c.mode(), ml::Px4Mode::kLand);
  EXPECT_TRUE(c.armed()) << "the failsafe lands, it does not drop the vehicle";
  const auto events = c.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].severity, 4);
  EXPECT_NE(events[0].text.find("offboard lost"), std::string::npos) << events[0].text;
  EXPECT_NEAR(events[0].t.seconds(), 11.02, 0.03);
  // Setpoints that come back do not take the vehicle back by themselves.
  stream(c, 11.22, 13.0, 20.0);
  EXPECT_EQ(c.mode(), ml::Px4Mode::kLand);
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
  ASSERT_EQ(c.command(at(1.5), set_mode(ml::Px4Mode::kOffboard), kReady).result,
            ml::MavResult::kAccepted);
  stream(c, 1.52, 2.2, 0.0, true);
  ASSERT_EQ(c.mode(), ml::Px4Mode::kOffboard);
  r = c.command(at(2.2), arm(1), kReady);
  EXPECT_EQ(r.result, ml::MavResult::kDenied);
  EXPECT_NE(r.reason.find("offboard"), std::string::npos) << r.reason;
  // With the stream back, it arms.
  stream(c, 2.22, 3.5, 10.0, true);
  ASSERT_EQ(c.mode(), ml::Px4Mode::kOffboard);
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
  ml::CommandLong acro = set_mode(ml::Px4Mode::kPosition);
  acro.param2 = 5.0f;
  EXPECT_EQ(c.command(at(0), acro, kReady).result, ml::MavResult::kUnsupported);
  ml::CommandLong nan_mode = set_mode(ml::Px4Mode::kPosition);
  nan_mode.param2 = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(c.command(at(0), nan_mode, kReady).result, ml::MavResult::kUnsupported);
  ml::CommandLong base_only = set_mode(ml::Px4Mode::kHold);
  base_only.param1 = 0.0f;
  EXPECT_EQ(c.command(at(0), base_only, kReady).result, ml::MavResult::kUnsupported);
  EXPECT_EQ(c.command(at(0), arm(0.5f), kReady).result, ml::MavResult::kDenied);
  EXPECT_EQ(c.mode(), ml::Px4Mode::kPosition);
  EXPECT_FALSE(c.armed());
}

TEST(Commander, ParametersAreReadStrictly) {
  const auto r = aerie::params::Reader::from_string(
      "offboard_stream_s: 1.0\noffboard_min_rate_hz: 2.0\noffboard_loss_timeout_s: 1.0\n"
      "offboard_loss_action: land\ndisarm_after_land_s: 2.0\n",
      "autopilot.yaml");
  EXPECT_TRUE(ap::CommanderParams::read(r) == ap::CommanderParams{})
      << "the defaults are PX4's: COM_OF_LOSS_T 1 s, COM_DISARM_LAND 2 s";
  const auto bad = aerie::params::Reader::from_string(
      "offboard_stream_s: 1.0\noffboard_min_rate_hz: 2.0\noffboard_loss_timeout_s: 1.0\n"
      "offboard_loss_action: crash\ndisarm_after_land_s: 2.0\n",
      "autopilot.yaml");
  try {
    (void)ap::CommanderParams::read(bad);
    FAIL() << "an unknown action was accepted";
  } catch (const aerie::params::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("offboard_loss_action"), std::string::npos) << e.what();
  }
}
