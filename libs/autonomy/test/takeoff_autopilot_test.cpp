// The takeoff autopilot on its own (takeoff_autopilot.hpp), as scripted
// time-stepped scenarios in the manner of PX4's failsafe tests: the rotor
// speeds it reads, the estimator's readiness and the time are scripted step
// by step at 20 Hz; the test checks the phases, the commands and the end.

#include "aerie/autonomy/takeoff_autopilot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <deque>
#include <functional>

#include "fake_vehicle.hpp"

namespace {

using namespace aerie::autonomy;
using aerie::Timestamp;
namespace test_support = aerie::autonomy::test_support;
using Eigen::Vector3d;

struct Script final : test_support::AutopilotScript {
  TakeoffParams params;
  TakeoffAutopilot ap;
  // The world: each rotor's speed at idle, and whether a re-initialised
  // estimator becomes ready (after `ready_after_s` of its wait).
  std::array<double, 4> idle_rpm;
  bool estimator_ready = true;
  double ready_after_s = 0.5;
  // Companion mode: the autopilot reports armed under offboard control this
  // long after it was asked (never, if negative).
  double autopilot_arms_after_s = 0.0;
  double arm_asked_t = -1.0;
  double reinit_t = -1.0;

  explicit Script(TakeoffParams p = {}, bool hop = false) : params(p), ap(p, Planner{}) {
    vehicle.nav = false;  // off while it sat on the charger
    idle_rpm.fill(p.nominal_rpm);
    in.state.p_WB = Vector3d(0, 0, 0.12);
    in.state.valid = true;
    in.health.initialised = in.health.valid = true;
    TakeoffGoal goal;
    goal.home_p_WB = in.state.p_WB;
    goal.hop = hop;
    ap.start(goal, Timestamp::from_seconds(t));
    phases.push_back(ap.phase());
  }

  void shape_inputs() override {
    // The RPM sensor: the idle speeds while spun up, nothing turning otherwise.
    aerie::msgs::RpmSample rpm;
    rpm.t = in.t;
    for (int i = 0; i < 4; ++i) rpm.rpm[i] = vehicle.idle ? idle_rpm[i] : 0.0;
    in.rpm = rpm;
    if (vehicle.reinits > 0 && reinit_t < 0.0) reinit_t = t;
    const bool ready = estimator_ready && reinit_t >= 0.0 && t - reinit_t >= ready_after_s;
    in.state.valid = ready || vehicle.reinits == 0;
    in.health.valid = in.health.initialised = in.state.valid;
    if (params.autopilot_arms) {
      if (vehicle.armed && arm_asked_t < 0.0) arm_asked_t = t;
      const bool shown = autopilot_arms_after_s >= 0.0 && arm_asked_t >= 0.0 &&
                         t - arm_asked_t >= autopilot_arms_after_s;
      in.armed = vehicle.armed && shown;
      in.motors_idle = false;
    }
  }
  Autopilot& autopilot() override { return ap; }
};

using V = std::vector<std::string>;

TEST(TakeoffAutopilot, AHealthyVehicleChecksItsMotorsReinitialisesAndClimbs) {
  Script s;
  s.run(60.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.phases, (V{"motor_spin_up", "motor_check", "motor_settle", "estimator_reinit",
                         "estimator_wait", "arm", "climb"}));
  EXPECT_TRUE(s.vehicle.nav);  // the navigation sensors back on for the flight
  EXPECT_EQ(s.vehicle.spin_ups, 1);
  EXPECT_EQ(s.vehicle.reinits, 1);
  EXPECT_EQ(s.vehicle.reinit_at, Vector3d(0, 0, 0.12));  // at the stored home
  EXPECT_EQ(s.vehicle.flown, (V{"takeoff climb"}));
  EXPECT_TRUE(s.vehicle.armed);
  EXPECT_EQ(std::count(s.events.begin(), s.events.end(), Event::kLiftoff), 1);
  // 1.5 s spun up, 1 s settling, 0.5 s for the estimator, then 2.88 m at 1 m/s.
  EXPECT_GT(s.t, s.params.spin_s + s.params.settle_s + 0.5 + 2.0);
}

TEST(TakeoffAutopilot, AMotorOffItsIdleSpeedIsRetriedThenFailsTheTakeoff) {
  TakeoffParams p;
  p.attempts = 3;
  Script s(p);
  s.idle_rpm[2] = p.nominal_rpm + p.tolerance_rpm + 50.0;
  s.run(120.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_EQ(s.vehicle.spin_ups, 3);
  EXPECT_EQ(s.ap.motor_check_attempts(), 3);
  EXPECT_NE(s.ap.result().find("motor 3 at"), std::string::npos) << s.ap.result();
  EXPECT_EQ(std::count(s.events.begin(), s.events.end(), Event::kMotorCheckFailed), 1);
  EXPECT_FALSE(s.vehicle.armed);
  EXPECT_EQ(s.vehicle.reinits, 0);  // never got as far as the estimator
  EXPECT_TRUE(s.vehicle.flown.empty());
}

TEST(TakeoffAutopilot, AMotorThatRecoversOnARetryPassesTheCheck) {
  Script s;
  s.idle_rpm[0] = 0.0;  // not turning at the first spin-up
  s.run(60.0, [&] { return s.vehicle.spin_ups == 2; });
  s.idle_rpm[0] = s.params.nominal_rpm;
  s.run(60.0);
  EXPECT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.vehicle.spin_ups, 2);
}

TEST(TakeoffAutopilot, AnEstimatorThatIsNeverReadyIsRetriedAPauseApartThenFails) {
  TakeoffParams p;
  p.estimator_attempts = 3;
  p.estimator_timeout_s = 4.0;
  p.estimator_pause_s = 2.0;
  Script s(p);
  s.estimator_ready = false;
  s.run(120.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_EQ(s.vehicle.reinits, 3);
  EXPECT_NE(s.ap.result().find("the estimator was not ready in 3 attempts"), std::string::npos)
      << s.ap.result();
  EXPECT_FALSE(s.vehicle.armed);
  // spin-up and check, settle, then three waits of 4 s with two pauses of 2 s.
  EXPECT_NEAR(s.t, p.spin_s + p.settle_s + 3 * p.estimator_timeout_s + 2 * p.estimator_pause_s,
              0.5);
}

TEST(TakeoffAutopilot, AHopSkipsTheChecksAndClimbsAtOnce) {
  Script s(TakeoffParams{}, /*hop=*/true);
  s.run(60.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.phases, (V{"arm", "climb"}));
  EXPECT_EQ(s.vehicle.spin_ups, 0);
  EXPECT_EQ(s.vehicle.reinits, 0);
  EXPECT_TRUE(s.events.empty());  // a hop is not a liftoff of a new flight
}

TakeoffParams companion_params() {
  TakeoffParams p;
  p.autopilot_arms = true;
  p.arm_timeout_s = 8.0;
  return p;
}

TEST(TakeoffAutopilot, InCompanionModeTheClimbWaitsForTheAutopilotToArm) {
  Script s(companion_params());
  s.autopilot_arms_after_s = 3.0;  // the stream, the mode switch, then arming
  double climb_asked_t = -1.0;
  s.run(60.0, [&] {
    if (climb_asked_t < 0.0 && !s.vehicle.flown.empty()) climb_asked_t = s.t;
    return false;
  });
  ASSERT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.phases, (V{"estimator_wait", "arm", "wait_armed", "climb"}));
  // The autopilot's motors and estimator: no check, no re-initialisation.
  EXPECT_EQ(s.vehicle.spin_ups, 0);
  EXPECT_EQ(s.vehicle.reinits, 0);
  // The climb is planned once armed, not while the autopilot was still on the pad.
  EXPECT_GE(climb_asked_t - s.arm_asked_t, s.autopilot_arms_after_s - 1e-9);
  EXPECT_LT(climb_asked_t - s.arm_asked_t, s.autopilot_arms_after_s + 0.11);
  EXPECT_EQ(s.count(Event::kLiftoff), 1);
}

TEST(TakeoffAutopilot, InCompanionModeAnAutopilotThatNeverArmsFailsTheTakeoff) {
  Script s(companion_params());
  s.autopilot_arms_after_s = -1.0;
  s.run(60.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_NE(s.ap.result().find("did not arm under offboard control within 8 s"), std::string::npos)
      << s.ap.result();
  EXPECT_TRUE(s.vehicle.flown.empty());
  EXPECT_FALSE(s.vehicle.armed);  // asked to disarm again
  EXPECT_EQ(s.count(Event::kLiftoff), 0);
  EXPECT_NEAR(s.t, 8.0, 0.2);
}

TEST(TakeoffAutopilot, InCompanionModeTheCompanionsOwnChecksRefuseToArmAndSayWhy) {
  Script s(companion_params());
  s.in.companion_checks = "the navigation camera has delivered no frame for 5 s";
  s.run(60.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_EQ(s.ap.result(),
            "the companion computer's pre-arm check failed: the navigation camera has delivered "
            "no frame for 5 s");
  EXPECT_FALSE(s.vehicle.armed) << "the autopilot was never asked";
  EXPECT_NEAR(s.t, s.params.arm_timeout_s, 0.2) << "waited for, up to the arming time-out";
}

TEST(TakeoffAutopilot, InCompanionModeACameraThatComesUpInTimeIsWaitedFor) {
  Script s(companion_params());
  s.in.companion_checks = "the navigation camera has delivered no frame yet";
  s.run(60.0, [&] { return s.t >= 1.0; });
  EXPECT_FALSE(s.vehicle.armed);
  s.in.companion_checks.clear();
  s.run(60.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.count(Event::kLiftoff), 1);
}

}  // namespace
