// The run's stopping rule (run_stop.hpp), as scripted time-stepped scenarios:
// the engine's state, rest and crash given tick by tick at the guidance rate.

#include "aerie/runtime/run_stop.hpp"

#include <gtest/gtest.h>

namespace {

using aerie::Timestamp;
using aerie::autonomy::MasterState;
using aerie::runtime::RunStop;
using aerie::runtime::RunStopParams;
using aerie::runtime::RunStopRule;

constexpr double kTick_s = 0.05;

struct Step {
  double until_s;
  MasterState state;
  bool resting;
  bool crashed = false;
};

// Steps the rule through the script; the time and verdict of the first stop.
std::pair<double, RunStop> first_stop(RunStopRule& rule, const std::vector<Step>& script) {
  double t = 0.0;
  for (const Step& s : script) {
    for (; t <= s.until_s + 1e-9; t += kTick_s) {
      const RunStop r = rule.update(Timestamp::from_seconds(t), s.state, s.resting, s.crashed);
      if (r != RunStop::kGoOn) return {t, r};
    }
  }
  return {t, RunStop::kGoOn};
}

RunStopParams params() {
  RunStopParams p;
  p.duration_s = 100.0;
  p.finish_flight_s = 20.0;
  p.settle_s = 5.0;
  return p;
}

TEST(RunStop, OnTheGroundTheRunEndsAtItsDuration) {
  RunStopRule rule(params());
  const auto [t, why] = first_stop(rule, {{200.0, MasterState::kCharging, true}});
  EXPECT_EQ(why, RunStop::kOver);
  EXPECT_NEAR(t, 100.0, kTick_s);
}

TEST(RunStop, AFlightInTheAirAtTheEndIsFlownToItsEnd) {
  RunStopRule rule(params());
  const auto [t, why] = first_stop(rule, {{90.0, MasterState::kCharging, true},
                                          {110.0, MasterState::kMission, false},
                                          {200.0, MasterState::kCharging, true}});
  EXPECT_EQ(why, RunStop::kOver);
  EXPECT_NEAR(t, 110.0 + kTick_s, kTick_s);  // the first tick back on the ground
}

TEST(RunStop, AFlightThatDoesNotEndIsCutAfterTheFinishTime) {
  RunStopRule rule(params());
  const auto [t, why] = first_stop(rule, {{500.0, MasterState::kLanding, false}});
  EXPECT_EQ(why, RunStop::kOver);
  EXPECT_NEAR(t, 120.0, kTick_s);
  EXPECT_EQ(rule.hard_end(), Timestamp::from_seconds(121.0));
}

TEST(RunStop, ACrashEndsTheRunAtOnce) {
  RunStopRule rule(params());
  const auto [t, why] = first_stop(
      rule, {{10.0, MasterState::kMission, false}, {50.0, MasterState::kMission, false, true}});
  EXPECT_EQ(why, RunStop::kCrash);
  EXPECT_NEAR(t, 10.0 + kTick_s, kTick_s);
}

TEST(RunStop, ATerminalStateEndsTheRunOnceTheVehicleRests) {
  for (MasterState terminal :
       {MasterState::kDone, MasterState::kGrounded, MasterState::kLandedAway}) {
    RunStopRule rule(params());
    const auto [t, why] = first_stop(rule, {{10.0, MasterState::kEmergencyLanding, false},
                                            {12.0, terminal, false},
                                            {50.0, terminal, true}});
    EXPECT_EQ(why, RunStop::kSettled) << aerie::autonomy::to_string(terminal);
    EXPECT_NEAR(t, 12.0 + kTick_s, kTick_s) << aerie::autonomy::to_string(terminal);
  }
}

TEST(RunStop, ATerminalStateThatNeverSettlesEndsTheRunAfterTheSettlingTime) {
  RunStopRule rule(params());
  const auto [t, why] = first_stop(
      rule, {{10.0, MasterState::kLanding, false}, {50.0, MasterState::kLandedAway, false}});
  EXPECT_EQ(why, RunStop::kSettled);
  EXPECT_NEAR(t, 10.0 + 5.0 + kTick_s, 2 * kTick_s);
}

TEST(RunStop, RestingInANonTerminalStateGoesOn) {
  RunStopRule rule(params());
  const auto [t, why] = first_stop(rule, {{99.0, MasterState::kStandby, true}});
  EXPECT_EQ(why, RunStop::kGoOn);
  EXPECT_STREQ(aerie::runtime::to_string(RunStop::kSettled), "settled");
}

}  // namespace
