// Companion mode's flight control against the autopilot fixture's
// commander, over UDP on the loopback, on one simulated clock stepped at
// 50 Hz: arming is the offboard entry sequence; the pilot is told what the
// autopilot reports; the emergency landing is the autopilot's AUTO.LAND;
// until it is engaged the stream holds the vehicle where it is;
// a disarm the autopilot refuses in the air leaves it armed, and says so.

#include "aerie/runtime/offboard_control.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "aerie/autopilot/loopback_fixture.hpp"

namespace ap = aerie::autopilot;
namespace co = aerie::companion;
namespace ml = aerie::mavlink;
namespace rt = aerie::runtime;
using aerie::Timestamp;

namespace {

constexpr ml::Endpoint kCompanion{1, 191}, kAutopilot{1, 1};

struct Bench {
  ap::LoopbackFixture fixture;
  co::TelemetryReader reader;
  rt::OffboardControl control{co::OffboardParams{}, ml::Autopilot::kPx4, kCompanion, kAutopilot,
                              reader.view()};
  double t = 0.0;
  bool landed = true;

  void run(double until_s, const aerie::msgs::TrajectoryPoint& ref) {
    for (; t < until_s - 1e-9; t += 0.02) {
      const Timestamp now = Timestamp::from_seconds(t);
      if (std::fmod(t + 1e-9, 1.0) < 0.02) fixture.companion_send(ml::Heartbeat{}, kCompanion);
      control.follow(now, ref);
      for (const ml::Message& m : control.take_messages(now)) fixture.companion_send(m, kCompanion);
      fixture.step(now, ap::Preflight{true, ""}, landed);
      for (const auto& [m, from] : fixture.companion_receive()) {
        if (const auto* a = std::get_if<ml::CommandAck>(&m))
          control.session().on_ack(now, *a, from);
        reader.on_message(m, from, t);
      }
    }
  }
};

}  // namespace

TEST(OffboardControl, ArmingIsTheOffboardEntryAndTheEmergencyIsTheAutopilotsLanding) {
  Bench b;
  aerie::msgs::TrajectoryPoint hover;
  hover.p_WB = Eigen::Vector3d(0, 0, 2);
  b.run(0.5, hover);
  b.control.arm_idle();
  EXPECT_TRUE(b.control.status().idle);
  EXPECT_FALSE(b.control.status().armed) << "nothing armed before the entry sequence";
  b.control.arm(Timestamp::from_seconds(b.t));
  b.run(1.5, hover);
  ASSERT_TRUE(b.fixture.link().setpoint());
  EXPECT_NEAR(b.fixture.link().setpoint()->p_WB.z(), 0.0, 1e-5)
      << "until engaged, the stream holds the vehicle where it is";
  b.run(4.0, hover);
  EXPECT_EQ(b.control.session().phase(), co::OffboardPhase::kEngaged) << b.control.session().why();
  EXPECT_TRUE(b.control.status().armed);
  EXPECT_FALSE(b.control.status().idle);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kOffboard);
  ASSERT_TRUE(b.fixture.link().setpoint());
  EXPECT_NEAR(b.fixture.link().setpoint()->p_WB.z(), 2.0, 1e-5);

  // In the air the autopilot refuses a disarm: the pilot is told it is armed.
  b.landed = false;
  b.run(4.2, hover);
  b.control.disarm();
  EXPECT_FALSE(b.control.status().armed) << "as asked, until the answer";
  b.run(5.0, hover);
  EXPECT_TRUE(b.fixture.commander.armed());
  EXPECT_TRUE(b.control.status().armed) << "the refusal is heard";

  b.control.engage_emergency_landing(Timestamp::from_seconds(b.t), 0.0);
  b.run(6.0, hover);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kLand);
  EXPECT_TRUE(b.control.status().emergency);
  // Down: the autopilot disarms after COM_DISARM_LAND.
  b.landed = true;
  b.run(9.0, hover);
  EXPECT_FALSE(b.fixture.commander.armed());
  EXPECT_FALSE(b.control.status().armed);
  EXPECT_FALSE(b.control.status().emergency);
}

// The autopilot takes over in the air (an operator's mode change from a
// ground station): the control says so with the autopilot's words, and
// streams no more. A disarm on the ground after a landing is no takeover.
TEST(OffboardControl, AnAutopilotThatTakesOverInTheAirIsSaidAndTheStreamStops) {
  Bench b;
  aerie::msgs::TrajectoryPoint hover;
  hover.p_WB = Eigen::Vector3d(0, 0, 2);
  b.control.arm(Timestamp{});
  b.run(4.0, hover);
  ASSERT_EQ(b.control.session().phase(), co::OffboardPhase::kEngaged) << b.control.session().why();
  b.landed = false;
  b.fixture.telemetry.landed = false;
  b.run(5.0, hover);
  EXPECT_EQ(b.control.status().taken_over, "");

  ml::CommandLong rtl;
  rtl.target_system = 1;
  rtl.command = static_cast<uint16_t>(ml::MavCmd::kDoSetMode);
  const ml::SetModeParams p = ml::set_mode_params(ml::Autopilot::kPx4, ml::FlightMode::kReturn);
  rtl.param1 = p.base, rtl.param2 = p.custom, rtl.param3 = p.sub;
  b.fixture.companion_send(rtl, {255, 190});  // the operator's ground station
  b.run(6.0, hover);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kReturn);
  EXPECT_NE(b.control.status().taken_over.find("the autopilot left OFFBOARD for AUTO.RTL"),
            std::string::npos)
      << b.control.status().taken_over;
  const uint64_t sent = b.fixture.link().stats().setpoints;
  b.run(7.0, hover);
  EXPECT_EQ(b.fixture.link().stats().setpoints, sent) << "nothing streamed once it has taken over";

  // Another flight: engaged, then down, and the autopilot disarms first.
  Bench g;
  g.control.arm(Timestamp{});
  g.run(4.0, hover);
  ASSERT_EQ(g.control.session().phase(), co::OffboardPhase::kEngaged);
  g.run(8.0, hover);  // landed 4 s: COM_DISARM_LAND disarms it
  EXPECT_FALSE(g.fixture.commander.armed());
  EXPECT_EQ(g.control.session().phase(), co::OffboardPhase::kEnded);
  EXPECT_EQ(g.control.status().taken_over, "") << "a landing the autopilot finished first";
}
