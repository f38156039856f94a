// The landing autopilot on its own (landing_autopilot.hpp), as scripted
// time-stepped scenarios in the manner of PX4's failsafe tests: the test
// shapes what the autopilot reads (the estimate, the tags in view, the pad
// estimate, the thrust) step by step at 20 Hz, a fake vehicle plays each
// trajectory for its duration, and the test checks the phases the autopilot
// goes through, what it commands and how it ends.

#include "aerie/autonomy/landing_autopilot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <functional>

#include "fake_vehicle.hpp"

namespace {

using namespace aerie::autonomy;
using aerie::Timestamp;
namespace test_support = aerie::autonomy::test_support;
using Eigen::Vector3d;

constexpr double kRest_m = 0.12;  // B above the pad surface at rest

// The world as the test scripts it. By default the pad is in view, its
// estimate converged on the surveyed pad, and the vehicle holds wherever the
// autopilot asks it to be: over the landing point, descending at the
// commanded speed until its feet touch.
struct World {
  bool tag_in_view = true;
  bool pad_converged = true;
  Vector3d pad_p_WP = Vector3d::Zero();
  double descent_drift_m = 0.0;  // how far the vehicle is off the line in the descent
  bool ground_holds = true;      // false: the feet never touch (descends on)
};

struct Script final : test_support::AutopilotScript {
  LandingParams params;
  LandingAutopilot ap;
  World world;

  explicit Script(LandingParams p = {}) : params(p), ap(p, Planner{}) {
    vehicle.armed = true;  // in the air
    in.state.valid = true;
    in.state.p_WB = Vector3d(5, 5, 4.12);
    in.reference.p_WB = in.state.p_WB;
    in.camera_rate_hz = 7.0;
    in.hover_thrust_mps2 = 9.8;
    in.thrust_mps2 = 9.8;
    LandingGoal goal;
    goal.home_p_WB = Vector3d(0, 0, kRest_m);
    goal.pad_p_WP = Vector3d::Zero();
    goal.rest_height_m = kRest_m;
    ap.start(goal, Timestamp::from_seconds(t));
    phases.push_back(ap.phase());
  }

  // The inputs of one step, from the world and the phase.
  void shape_inputs() override {
    in.camera_on = vehicle.camera;
    if (world.tag_in_view && vehicle.camera) in.last_tag_seen = in.t;
    aerie::msgs::PadEstimate pad;
    pad.initialised = pad.converged = world.pad_converged;
    pad.p_WP = world.pad_p_WP;
    in.pad = pad;
    const std::string& phase = ap.phase();
    const Vector3d over = world.pad_p_WP + Vector3d(0, 0, kRest_m);
    if (phase == "settle") in.state.p_WB = over + Vector3d(0, 0, params.align_height_m);
    if (phase == "descend") {
      const double floor = world.ground_holds ? over.z() : -100.0;
      in.state.p_WB =
          Vector3d(over.x() + world.descent_drift_m, over.y(),
                   std::max(floor, in.state.p_WB.z() - params.descent_speed_mps * 0.05));
      const bool down = world.ground_holds && in.state.p_WB.z() <= over.z() + 1e-9;
      in.state.v_WB.z() = down ? 0.0 : -params.descent_speed_mps;
      in.thrust_mps2 = down ? 2.0 : 9.8;
    }
    in.reference.p_WB = in.state.p_WB;
  }

  Autopilot& autopilot() override { return ap; }
};

using V = std::vector<std::string>;

TEST(LandingAutopilot, ThePadInViewIsLandedOnInThePapersSequence) {
  Script s;
  s.run(300.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.phases, (V{"return", "look", "converge", "align", "settle", "descend"}));
  EXPECT_EQ(s.vehicle.flown, (V{"return", "align", "descent"}));
  EXPECT_EQ(s.count(Event::kPadFound), 1);
  EXPECT_FALSE(s.vehicle.armed);   // motors off on the pad
  EXPECT_FALSE(s.vehicle.camera);  // and the camera
  EXPECT_EQ(s.vehicle.pad_resets, 1);
  EXPECT_EQ(s.ap.approaches(), 1);
  EXPECT_FALSE(s.ap.searched());
}

TEST(LandingAutopilot, ThePadOutOfViewIsSearchedForAndFoundOnTheSpiral) {
  Script s;
  s.world.tag_in_view = false;
  s.run(300.0, [&] { return s.ap.phase() == "search"; });
  ASSERT_EQ(s.ap.phase(), "search");
  // One look of look_s with the camera on, then the spiral.
  EXPECT_EQ(s.vehicle.flown, (V{"return", "to search", "spiral search"}));
  const double search_began = s.t;
  s.run(search_began + 10.0);
  s.world.tag_in_view = true;
  s.run(300.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_TRUE(s.ap.searched());
  // The search time is measured from the timestamps: 10 s, and one step more.
  EXPECT_NEAR(s.ap.search_s(), 10.0, 0.06);
}

TEST(LandingAutopilot, ASpiralThatEndsWithoutATagFailsTheLanding) {
  Script s;
  s.world.tag_in_view = false;
  s.run(3600.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_EQ(s.ap.result(), "the spiral search ended without a tag in view");
  EXPECT_EQ(s.count(Event::kPadNotFound), 1);
  EXPECT_FALSE(s.vehicle.camera);
}

TEST(LandingAutopilot, ABlindCameraIsWaitedForAndThenTheLandingFails) {
  LandingParams p;
  p.camera_wait_s = 20.0;
  Script s(p);
  s.world.tag_in_view = false;
  s.in.camera_rate_hz = 0.0;  // no frames
  s.run(300.0, [&] { return s.ap.phase() == "look"; });
  const double look_began = s.t;
  s.run(300.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_NE(s.ap.result().find("the camera gave too few frames"), std::string::npos);
  EXPECT_NEAR(s.t - look_began, p.camera_wait_s, 0.11);
  EXPECT_EQ(s.vehicle.flown, (V{"return"}));  // no search flown blind
}

TEST(LandingAutopilot, ALateralErrorAtTheDecisionHeightAbortsAndEveryApproachIsRetried) {
  Script s;
  // Settled over the landing point, then blown 0.3 m off it on the way
  // down: over lateral_tolerance_m at the decision height, every time.
  s.world.descent_drift_m = 0.3;
  s.run(600.0);
  ASSERT_EQ(s.ap.status(), ActionStatus::kFailed);
  EXPECT_EQ(s.count(Event::kApproachAborted), s.params.max_approaches);
  EXPECT_EQ(s.count(Event::kLandingFailed), 1);
  EXPECT_EQ(s.ap.approaches(), s.params.max_approaches);
  EXPECT_NE(s.ap.result().find("landing failed after 3 approaches"), std::string::npos)
      << s.ap.result();
}

TEST(LandingAutopilot, APadLostInTheDescentRestartsTheApproach) {
  Script s;
  s.run(300.0, [&] { return s.ap.phase() == "descend"; });
  ASSERT_EQ(s.ap.phase(), "descend");
  s.world.tag_in_view = false;
  s.run(s.t + s.params.pad_lost_s + 0.5);
  EXPECT_EQ(s.count(Event::kPadLost), 1);
  EXPECT_EQ(s.count(Event::kApproachAborted), 1);
  EXPECT_EQ(s.vehicle.flown.back(), "climb back");
  s.world.tag_in_view = true;
  s.run(600.0);
  EXPECT_EQ(s.ap.status(), ActionStatus::kSucceeded) << s.ap.result();
  EXPECT_EQ(s.ap.approaches(), 2);
}

TEST(LandingAutopilot, ADescentThatNeverTouchesDownIsAbortedAfterTheTimeout) {
  Script s;
  s.world.ground_holds = false;
  s.run(300.0, [&] { return s.ap.phase() == "descend"; });
  ASSERT_EQ(s.vehicle.flown.back(), "descent");
  const double line_ends_s = s.t + 0.05 + s.vehicle.durations_s.back();  // it starts next step
  s.run(300.0, [&] { return s.count(Event::kApproachAborted) > 0; });
  ASSERT_EQ(s.count(Event::kApproachAborted), 1);
  EXPECT_NEAR(s.t - line_ends_s, s.params.touchdown_timeout_s, 0.11);
  EXPECT_EQ(s.ap.status(), ActionStatus::kActive);  // climbing back to try again
}

}  // namespace
