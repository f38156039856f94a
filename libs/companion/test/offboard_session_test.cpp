// The companion's offboard session against the autopilot fixture's
// commander, over UDP on the loopback, both on one simulated clock stepped
// at 50 Hz: the stream comes first, OFFBOARD is asked for after it, arming
// is refused while the autopilot's checks fail (and the reason is kept),
// asked again and granted; the companion's silence then brings the
// autopilot's failsafe, which ends the session with the autopilot's words.

#include "aerie/companion/offboard_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <variant>

#include "aerie/autopilot/loopback_fixture.hpp"
#include "aerie/mavlink/local_ned.hpp"

namespace ap = aerie::autopilot;
namespace co = aerie::companion;
namespace ml = aerie::mavlink;
using aerie::Timestamp;

namespace {

constexpr ml::Endpoint kCompanion{1, 191}, kAutopilot{1, 1};

ap::CommanderParams commander_for(ml::Autopilot a) {
  ap::CommanderParams p;
  p.autopilot = a;
  return p;
}

struct Bench {
  explicit Bench(ml::Autopilot a = ml::Autopilot::kPx4)
      : fixture(commander_for(a)), session{co::OffboardParams{}, a, kCompanion, kAutopilot} {}
  ap::LoopbackFixture fixture;
  co::TelemetryReader reader;
  co::OffboardSession session;
  double t = 0.0;
  std::set<co::OffboardPhase> phases;

  // Both sides to `until_s`; the autopilot's checks pass from `ready_at_s`;
  // a silent companion sends nothing (its process stopped).
  void run(double until_s, double ready_at_s, bool silent = false) {
    for (; t < until_s - 1e-9; t += 0.02) {
      const Timestamp now = Timestamp::from_seconds(t);
      if (!silent) {
        if (std::fmod(t + 1e-9, 1.0) < 0.02) fixture.companion_send(ml::Heartbeat{}, kCompanion);
        for (const ml::Message& m : session.step(now, reader.view()))
          fixture.companion_send(m, kCompanion);
      }
      const ap::Preflight pre = t >= ready_at_s
                                    ? ap::Preflight{true, ""}
                                    : ap::Preflight{false, "the estimator is not ready"};
      fixture.step(now, pre, false);
      for (const auto& [m, from] : fixture.companion_receive()) {
        if (const auto* a = std::get_if<ml::CommandAck>(&m)) session.on_ack(now, *a, from);
        reader.on_message(m, from, t);
      }
      phases.insert(session.phase());
    }
  }
};

}  // namespace

TEST(OffboardSession, StreamsFirstIsRefusedUntilTheChecksPassThenEngages) {
  Bench b;
  aerie::msgs::TrajectoryPoint hover;
  hover.p_WB = Eigen::Vector3d(0, 0, 2);
  b.session.set_reference(hover);
  b.session.engage(Timestamp{});
  b.run(1.4, 3.0);
  EXPECT_EQ(b.session.phase(), co::OffboardPhase::kStreaming) << "no switch before 1.5 s of stream";
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kPosition);
  b.run(2.5, 3.0);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kOffboard);
  EXPECT_TRUE(b.phases.count(co::OffboardPhase::kRefused))
      << "armed too early: " << b.session.why();
  EXPECT_NE(
      b.session.why().find("arming refused (DENIED): arming refused: the estimator is not ready"),
      std::string::npos)
      << b.session.why();
  EXPECT_FALSE(b.fixture.commander.armed());
  b.run(8.0, 3.0);
  EXPECT_EQ(b.session.phase(), co::OffboardPhase::kEngaged) << b.session.why();
  EXPECT_TRUE(b.fixture.commander.armed());
  EXPECT_TRUE(b.reader.view().armed);
  EXPECT_EQ(b.reader.view().autopilot, kAutopilot);
  ASSERT_TRUE(b.reader.view().clock);
  EXPECT_NEAR(b.reader.view().clock->seconds(), 8.0, 0.1) << "the autopilot's clock";
  ASSERT_TRUE(b.fixture.link().setpoint());
  EXPECT_NEAR(b.fixture.link().setpoint()->p_WB.z(), 2.0, 1e-5) << "the setpoint, back in ENU";
}

TEST(OffboardSession, TheAutopilotsFailsafeEndsTheSessionWithItsWords) {
  Bench b;
  aerie::msgs::TrajectoryPoint hover;
  hover.p_WB = Eigen::Vector3d(0, 0, 2);
  b.session.set_reference(hover);
  b.session.engage(Timestamp{});
  b.run(4.0, 0.0);
  ASSERT_EQ(b.session.phase(), co::OffboardPhase::kEngaged) << b.session.why();
  b.run(6.0, 0.0, /*silent=*/true);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kLand) << "COM_OF_LOSS_T: 1 s";
  b.run(6.5, 0.0);
  EXPECT_EQ(b.session.phase(), co::OffboardPhase::kEnded);
  EXPECT_EQ(b.session.why(),
            "the autopilot left OFFBOARD for AUTO.LAND: offboard lost: failsafe AUTO.LAND");
  b.run(10.0, 0.0);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kLand) << "never asked back without engage";
}

// ArduCopter's GUIDED: the same stream first (harmless there), GUIDED, arming,
// and on the ground MAV_CMD_NAV_TAKEOFF; then the companion's silence is
// ArduPilot's GCS failsafe (FS_GCS_TIMEOUT 5 s), which ends the session.
TEST(OffboardSession, WithArduPilotGuidedArmsThenTakesOffAndTheGcsFailsafeEndsIt) {
  Bench b(ml::Autopilot::kArduPilot);
  aerie::msgs::TrajectoryPoint hover;
  hover.p_WB = Eigen::Vector3d(0, 0, 2);
  b.session.set_reference(hover);
  b.session.engage(Timestamp{});
  b.run(6.0, 0.0);
  ASSERT_EQ(b.session.phase(), co::OffboardPhase::kEngaged) << b.session.why();
  EXPECT_TRUE(b.phases.count(co::OffboardPhase::kTakingOff));
  EXPECT_EQ(b.reader.view().firmware, ml::Autopilot::kArduPilot);
  EXPECT_EQ(b.reader.view().mode, ml::FlightMode::kOffboard) << "GUIDED, custom mode 4";
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kOffboard);
  EXPECT_TRUE(b.fixture.commander.armed());
  ASSERT_TRUE(b.fixture.commander.takeoff());
  EXPECT_DOUBLE_EQ(b.fixture.commander.takeoff()->altitude_m, 1.0) << "takeoff_altitude_m";
  EXPECT_FALSE(b.fixture.commander.on_ground());

  b.run(10.0, 0.0, /*silent=*/true);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kOffboard)
      << "the stream stopping is no failsafe in GUIDED, nor is a silence shorter than 5 s";
  b.run(12.0, 0.0, /*silent=*/true);
  EXPECT_EQ(b.fixture.commander.mode(), ml::FlightMode::kLand);
  b.run(12.5, 0.0);
  EXPECT_EQ(b.session.phase(), co::OffboardPhase::kEnded);
  EXPECT_EQ(b.session.why(), "the autopilot left GUIDED for LAND: GCS failsafe: LAND");
}

TEST(TelemetryReader, FollowsTheFirstAutopilotHeardAndNoOneElse) {
  co::TelemetryReader r;
  ml::Heartbeat gcs;
  gcs.autopilot = ml::kAutopilotInvalid;
  r.on_message(gcs, {255, 190}, 0.0);
  EXPECT_FALSE(r.view().autopilot) << "a ground station is not an autopilot";
  EXPECT_TRUE(r.link_lost(0.0, 3.0));
  ml::Heartbeat px4;
  px4.autopilot = ml::kAutopilotPx4;
  px4.base_mode = ml::kModeFlagCustomModeEnabled | ml::kModeFlagSafetyArmed;
  px4.custom_mode = ml::custom_mode(ml::Autopilot::kPx4, ml::FlightMode::kHold);
  r.on_message(px4, kAutopilot, 1.0);
  r.on_message(ml::Heartbeat{}, {2, 1}, 1.0);  // a second vehicle
  EXPECT_EQ(r.view().autopilot, kAutopilot);
  EXPECT_TRUE(r.view().armed);
  EXPECT_EQ(r.view().mode, ml::FlightMode::kHold);
  EXPECT_EQ(r.view().firmware, ml::Autopilot::kPx4);
  EXPECT_FALSE(r.link_lost(3.5, 3.0));
  EXPECT_TRUE(r.link_lost(4.5, 3.0)) << "no heartbeat for 3 s of wall time";

  ml::LocalPositionNed other;
  other.time_boot_ms = 99'000;
  r.on_message(other, {2, 1}, 1.0);
  EXPECT_FALSE(r.view().clock) << "another system's clock is not ours";
  ml::LocalPositionNed p;
  p.time_boot_ms = 5'000;
  p.x = 1.0f, p.y = 2.0f, p.z = -3.0f;  // NED
  ml::AttitudeQuaternion q;
  q.time_boot_ms = 5'010;
  q.q1 = 1.0f;
  r.on_message(p, kAutopilot, 1.1);
  EXPECT_FALSE(r.view().estimate.valid) << "no attitude yet";
  r.on_message(q, kAutopilot, 1.1);
  ASSERT_TRUE(r.view().estimate.valid);
  EXPECT_NEAR(r.view().estimate.p_WB.x(), 2.0, 1e-6) << "east";
  EXPECT_NEAR(r.view().estimate.p_WB.z(), 3.0, 1e-6) << "up";
  EXPECT_EQ(r.view().clock->ns(), 5'010'000'000);
  p.time_boot_ms = 10;  // the autopilot rebooted
  r.on_message(p, kAutopilot, 1.2);
  EXPECT_EQ(r.view().clock->ns(), 5'010'000'000) << "the companion's clock never runs back";

  ml::BatteryStatus b;
  b.voltages[0] = 16'250;
  b.current_battery = -310;
  b.battery_remaining = 42;
  b.charge_state = 7;
  r.on_message(b, kAutopilot, 1.3);
  EXPECT_DOUBLE_EQ(*r.view().battery_v, 16.25);
  EXPECT_DOUBLE_EQ(*r.view().battery_a, -3.1);
  EXPECT_DOUBLE_EQ(*r.view().battery_remaining, 0.42);
  EXPECT_TRUE(r.view().charging);
  ml::StatusText s;
  const std::string words = "preflight fail: gyro";
  std::copy(words.begin(), words.end(), s.text.begin());
  r.on_message(s, kAutopilot, 1.4);
  EXPECT_EQ(r.take_texts(), std::vector<std::string>{words});
  EXPECT_TRUE(r.take_texts().empty());
}

// ODOMETRY, once it comes, is the estimate (one message, one time); the raw
// IMU and the GPS fix are read too; an ODOMETRY of invalid quality makes the
// estimate invalid.
TEST(TelemetryReader, OdometryIsTheEstimateAndTheImuAndGpsAreRead) {
  co::TelemetryReader r;
  ml::Heartbeat px4;
  px4.autopilot = ml::kAutopilotPx4;
  r.on_message(px4, kAutopilot, 0.0);
  aerie::msgs::StateEstimate e;
  e.p_WB = Eigen::Vector3d(1, 2, 3);
  e.v_WB = Eigen::Vector3d(0.5, -0.2, 0.1);
  e.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  e.valid = true;
  r.on_message(ml::odometry_of(e, 7'000'000), kAutopilot, 0.1);
  ASSERT_TRUE(r.view().estimate.valid);
  EXPECT_LT((r.view().estimate.p_WB - e.p_WB).norm(), 1e-5);
  EXPECT_LT((r.view().estimate.v_WB - e.v_WB).norm(), 1e-5) << "the body velocity, rotated back";
  EXPECT_LT(r.view().estimate.q_WB.angularDistance(e.q_WB), 1e-5);
  EXPECT_EQ(r.view().estimate.t.ns(), 7'000'000'000);
  EXPECT_EQ(r.view().clock->ns(), 7'000'000'000);
  ml::LocalPositionNed p;
  p.time_boot_ms = 7'100;
  p.x = 50.0f;
  ml::AttitudeQuaternion q;
  q.time_boot_ms = 7'100;
  r.on_message(p, kAutopilot, 0.2);
  r.on_message(q, kAutopilot, 0.2);
  EXPECT_LT((r.view().estimate.p_WB - e.p_WB).norm(), 1e-5) << "ODOMETRY stays the estimate";

  ml::HighresImu imu;
  imu.time_usec = 7'050'000;
  imu.zacc = -9.8f;  // FRD at rest
  imu.xgyro = 0.1f;
  r.on_message(imu, kAutopilot, 0.3);
  ASSERT_TRUE(r.view().imu);
  EXPECT_NEAR(r.view().imu->f_B.z(), 9.8, 1e-5) << "+g up in FLU";
  EXPECT_NEAR(r.view().imu->w_B.x(), 0.1, 1e-6);
  imu.xacc = std::numeric_limits<float>::quiet_NaN();
  imu.zacc = 0.0f;
  r.on_message(imu, kAutopilot, 0.35);
  EXPECT_NEAR(r.view().imu->f_B.z(), 9.8, 1e-5) << "a sample that is not finite is dropped";
  ml::GpsRawInt g;
  g.fix_type = 3;
  g.satellites_visible = 14;
  r.on_message(g, kAutopilot, 0.4);
  EXPECT_EQ(r.view().gps_fix_type, 3);
  EXPECT_EQ(r.view().gps_satellites, 14);

  auto never = ml::odometry_of(e, UINT64_MAX);  // no boot time: dropped
  r.on_message(never, kAutopilot, 0.45);
  EXPECT_EQ(r.view().clock->ns(), 7'100'000'000);
  imu.time_usec = UINT64_MAX;
  r.on_message(imu, kAutopilot, 0.45);
  EXPECT_EQ(r.view().imu->t.ns(), 7'050'000'000);

  auto bad = ml::odometry_of(e, 7'200'000);
  bad.quality = -1;
  r.on_message(bad, kAutopilot, 0.5);
  EXPECT_FALSE(r.view().estimate.valid);
  auto other_frame = ml::odometry_of(e, 7'300'000);
  other_frame.frame_id = 8;  // MAV_FRAME_BODY_NED
  r.on_message(other_frame, kAutopilot, 0.6);
  EXPECT_FALSE(r.view().estimate.valid) << "a frame it does not read";
}

TEST(OffboardSession, AnAcceptedSwitchTheHeartbeatNeverShowsIsNotTakenForOne) {
  co::OffboardSession session(co::OffboardParams{}, ml::Autopilot::kPx4, kCompanion, kAutopilot);
  co::AutopilotView view;  // its heartbeat says POSCTL throughout
  view.autopilot = kAutopilot;
  view.mode = ml::FlightMode::kPosition;
  session.set_reference(aerie::msgs::TrajectoryPoint{});
  session.engage(Timestamp{});
  bool answered = false;
  for (double t = 0.0; t < 6.0; t += 0.02) {
    const Timestamp now = Timestamp::from_seconds(t);
    for (const ml::Message& m : session.step(now, view)) {
      const auto* c = std::get_if<ml::CommandLong>(&m);
      if (!c || answered) continue;
      ml::CommandAck a;
      a.command = c->command;
      a.result = static_cast<uint8_t>(ml::MavResult::kAccepted);
      session.on_ack(now, a, kAutopilot);
      answered = true;
    }
    if (session.phase() == co::OffboardPhase::kRefused) break;
  }
  EXPECT_TRUE(answered);
  EXPECT_EQ(session.phase(), co::OffboardPhase::kRefused);
  EXPECT_EQ(session.why(), "OFFBOARD accepted, but the autopilot's heartbeat never showed it");
}
