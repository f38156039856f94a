// The master state machine's table (paper §7.2): deterministic, complete
// for the paper's flights, and inert for events a state does not expect.

#include "aerie/autonomy/master.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <utility>

namespace {

using aerie::autonomy::Event;
using aerie::autonomy::MasterState;
using aerie::autonomy::MasterStateMachine;
using aerie::autonomy::transitions;
using S = MasterState;
using E = Event;

TEST(Master, EachStateReactsToAnEventInOneWayOnly) {
  std::set<std::pair<int, int>> seen;
  for (const auto& t : transitions()) {
    EXPECT_TRUE(seen.insert({static_cast<int>(t.from), static_cast<int>(t.event)}).second)
        << to_string(t.from) << " + " << to_string(t.event) << " appears twice";
    EXPECT_NE(to_string(t.from), "?");
    EXPECT_NE(to_string(t.event), "?");
  }
}

TEST(Master, EveryStateIsReachableFromIdle) {
  std::set<S> reached{S::kIdle};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& t : transitions()) {
      if (reached.count(t.from) && reached.insert(t.to).second) grew = true;
    }
  }
  for (S s : {S::kTakeoff, S::kMission, S::kLanding, S::kEmergencyLanding, S::kEmergencyControl,
              S::kAutopilotControl, S::kCharging, S::kRelanding, S::kStandby, S::kLandedAway,
              S::kGrounded, S::kDone}) {
    EXPECT_TRUE(reached.count(s)) << to_string(s);
  }
}

// The paper's four flights (§8.2) as event scripts.
TEST(Master, ThePapersFourFlights) {
  MasterStateMachine m;
  const auto run = [&](std::initializer_list<Event> events) {
    std::vector<S> states;
    for (Event e : events) states.push_back(m.react(e));
    return states;
  };
  EXPECT_EQ(run({E::kStart, E::kTakeoffDone, E::kMissionDone, E::kPadFound, E::kTouchdown}),
            (std::vector<S>{S::kTakeoff, S::kMission, S::kLanding, S::kLanding, S::kCharging}));
  EXPECT_EQ(run({E::kChargingComplete, E::kTakeoffDone, E::kBatteryLow, E::kTouchdown}),
            (std::vector<S>{S::kTakeoff, S::kMission, S::kLanding, S::kCharging}));
  EXPECT_EQ(
      run({E::kChargingComplete, E::kTakeoffDone, E::kMissionDone, E::kPadFound, E::kTouchdown}),
      (std::vector<S>{S::kTakeoff, S::kMission, S::kLanding, S::kLanding, S::kCharging}));
  EXPECT_EQ(run({E::kChargingComplete, E::kTakeoffDone, E::kBatteryCritical, E::kTouchdown}),
            (std::vector<S>{S::kTakeoff, S::kMission, S::kEmergencyLanding, S::kLandedAway}));
}

TEST(Master, UnexpectedEventsChangeNothing) {
  MasterStateMachine m(S::kCharging);
  for (Event e : {E::kTakeoffDone, E::kMissionDone, E::kBatteryLow, E::kPadFound, E::kTouchdown,
                  E::kStateEstimateLost}) {
    EXPECT_EQ(m.react(e), S::kCharging) << to_string(e);
  }
  // A landed-away vehicle waits for a human: nothing makes it fly.
  MasterStateMachine away(S::kLandedAway);
  for (const auto& t : transitions()) EXPECT_EQ(away.react(t.event), S::kLandedAway);
}

TEST(Master, FailurePathsEndInTheSafeStates) {
  MasterStateMachine m;
  m.react(E::kStart);
  // A failed motor check alone decides nothing: the engine then aborts the
  // takeoff (transient) or fails it (persistent).
  EXPECT_EQ(m.react(E::kMotorCheckFailed), S::kTakeoff);
  EXPECT_EQ(m.react(E::kTakeoffAborted), S::kStandby);
  EXPECT_EQ(m.react(E::kRetryTakeoff), S::kTakeoff);
  EXPECT_EQ(m.react(E::kTakeoffFailed), S::kGrounded);
  MasterStateMachine low;
  EXPECT_EQ(low.react(E::kChargeNeeded), S::kCharging);
  MasterStateMachine c(S::kCharging);
  EXPECT_EQ(c.react(E::kChargingFailed), S::kRelanding);
  EXPECT_EQ(c.react(E::kTouchdown), S::kCharging);
  EXPECT_EQ(c.react(E::kChargeRetriesExhausted), S::kGrounded);
  MasterStateMachine l(S::kLanding);
  EXPECT_EQ(l.react(E::kPadNotFound), S::kEmergencyLanding);
  EXPECT_EQ(l.react(E::kStateEstimateLost), S::kEmergencyControl);
  EXPECT_EQ(l.react(E::kTouchdown), S::kLandedAway);
  MasterStateMachine r;
  EXPECT_EQ(r.react(E::kResumedInFlight), S::kLanding);
}

TEST(Master, AirborneStates) {
  for (S s : {S::kTakeoff, S::kMission, S::kLanding, S::kEmergencyLanding, S::kEmergencyControl,
              S::kRelanding}) {
    EXPECT_TRUE(MasterStateMachine::airborne(s)) << to_string(s);
  }
  for (S s : {S::kIdle, S::kCharging, S::kStandby, S::kLandedAway, S::kGrounded, S::kDone}) {
    EXPECT_FALSE(MasterStateMachine::airborne(s)) << to_string(s);
  }
}

TEST(Master, StatesAreFoundByName) {
  for (const auto& t : transitions()) {
    EXPECT_EQ(aerie::autonomy::master_state_named(to_string(t.to)), t.to);
  }
  EXPECT_FALSE(aerie::autonomy::master_state_named("hovering").has_value());
}

}  // namespace

namespace {

// docs/autonomy.md carries the same table between its transitions markers.
TEST(Docs, TransitionTableMatchesTheCode) {
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/docs/autonomy.md");
  ASSERT_TRUE(in) << "docs/autonomy.md not found";
  std::set<std::string> documented;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("transitions:begin") != std::string::npos) inside = true;
    if (line.find("transitions:end") != std::string::npos) inside = false;
    if (!inside || line.rfind("| `", 0) != 0) continue;
    std::string row;
    for (char c : line) {
      if (c != '`' && c != ' ') row += c;
    }
    documented.insert(row);
  }
  std::set<std::string> coded;
  for (const auto& t : transitions()) {
    std::string row = "|";
    for (std::string_view part : {to_string(t.from), to_string(t.event), to_string(t.to)}) {
      row.append(part);
      row.push_back('|');
    }
    coded.insert(row);
  }
  EXPECT_EQ(documented, coded);
}

}  // namespace
