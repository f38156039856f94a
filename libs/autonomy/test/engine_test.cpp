// The engine's failsafe logic as scripted, time-stepped scenarios (the PX4
// way): no simulator, a fake vehicle that plays trajectories for their
// duration, and sensor reports written by the test.

#include "aerie/autonomy/engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <filesystem>

#include "aerie/vision/pad_filter.hpp"
#include "fake_vehicle.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerie::autonomy;
using aerie::Timestamp;
using aerie::autonomy::test_support::FakeVehicle;
using Eigen::Vector3d;

EngineConfig config() {
  EngineConfig c;
  c.params.battery.ocv_per_cell = {0.0,  3.27, 0.05, 3.61, 0.10, 3.69, 0.20, 3.73,
                                   0.30, 3.77, 0.40, 3.79, 0.50, 3.82, 0.60, 3.87,
                                   0.70, 3.92, 0.80, 3.97, 0.90, 4.06, 1.0,  4.20};
  c.params.battery.critical_v_per_cell = 3.7;
  // The default limits and planner (those of a Pelican-class vehicle).
  // A 60 s "mission": a line out and nothing else matters here.
  c.mission = c.planner.line(Vector3d(0, 0, 3), Vector3d(60, 0, 3), 1.0, 0.0);
  c.surveyed_home_p_WB = Vector3d(0, 0, 0.12);
  c.rest_height_m = 0.12;
  return c;
}

// A scripted run: the vehicle, the inputs the test shapes, 20 Hz steps.
struct Script {
  std::unique_ptr<Engine> engine;
  FakeVehicle vehicle;
  VehicleInputs in;
  double t = 0.0;
  explicit Script(EngineConfig c, Storage* storage = nullptr)
      : engine(Engine::create(std::move(c), storage).value()) {
    in.state.valid = true;
    in.state.p_WB = Vector3d(0, 0, 0.12);
    in.health.initialised = in.health.valid = true;
    battery(12.6, 0.0);
  }
  void battery(double volts, double amps) {
    in.battery = aerie::msgs::BatteryStatus{Timestamp::from_seconds(t), volts, amps};
  }
  // Runs until `until_s`, or until `stop` returns true.
  template <class F = bool (*)(const Script&)>
  void run(
      double until_s, F stop = [](const Script&) { return false; }) {
    while (t < until_s && !stop(*this)) {
      t += 0.05;
      in.t = Timestamp::from_seconds(t);
      if (in.battery) in.battery->t = in.t;  // fresh reports every tick
      if (in.charger) in.charger->t = in.t;
      if (in.rpm) in.rpm->t = in.t;
      vehicle.tick(t, in);
      engine->step(in, vehicle);
    }
  }
  [[nodiscard]] std::vector<std::string> events() const {
    std::vector<std::string> out;
    for (const auto& e : engine->events()) {
      if (e.event.rfind("health:", 0) != 0) out.push_back(e.event);
    }
    return out;
  }
};

bool in(const Script& x, MasterState s) {
  return x.engine->state() == s;
}

// A failed motor check aborts the takeoff: the vehicle stays on the pad
// (standby) and tries again after a back-off that doubles; the sixth abort in
// a row is a persistent fault and grounds it, with the reason.
TEST(Engine, AMotorCheckThatKeepsFailingIsRetriedWithBackOffThenGrounded) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 900.0, 1432.0};  // motor 3 slow
  s.run(120.0, [](const Script& x) { return in(x, MasterState::kStandby); });
  EXPECT_EQ(s.events(),
            (std::vector<std::string>{"start", "motor_check_failed", "takeoff_aborted"}));
  EXPECT_FALSE(s.vehicle.armed);
  EXPECT_EQ(s.vehicle.reinits, 0);  // never got as far as the estimator
  // Ten tries of 1.5 s spin-up and 1 s pause each.
  EXPECT_GT(s.t, 10 * 1.5 + 9 * 1.0 - 0.5);
  EXPECT_LT(s.t, 10 * 2.5 + 2.0);
  std::vector<double> retries;  // when each standby ended
  for (double from = s.t; !in(s, MasterState::kGrounded) && s.t < 5000.0;) {
    s.run(5000.0, [](const Script& x) { return !in(x, MasterState::kStandby); });
    retries.push_back(s.t - from);
    s.run(5000.0, [](const Script& x) {
      return in(x, MasterState::kStandby) || in(x, MasterState::kGrounded);
    });
    from = s.t;
  }
  ASSERT_EQ(s.engine->state(), MasterState::kGrounded);
  ASSERT_EQ(retries.size(), 5u);
  const double expected[] = {60, 120, 240, 480, 960};
  for (size_t i = 0; i < 5; ++i) EXPECT_NEAR(retries[i], expected[i], 0.06) << i;
  EXPECT_EQ(s.events().back(), "takeoff_failed");
  ASSERT_TRUE(s.engine->grounded_reason());
  EXPECT_NE(s.engine->grounded_reason()->find("persistent: 6 takeoffs in a row aborted"),
            std::string::npos)
      << *s.engine->grounded_reason();
  EXPECT_NE(s.engine->grounded_reason()->find("motor 3 at 900 rpm"), std::string::npos);
  EXPECT_EQ(s.engine->flight_count(), 0);  // never airborne
}

TEST(Engine, AMotorCheckThatPassesOnALaterTryFliesOn) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 900.0, 1432.0};
  s.run(300.0, [](const Script& x) { return x.engine->aborted_takeoffs() == 2; });
  ASSERT_EQ(s.engine->state(), MasterState::kStandby);
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};  // the cable reseated itself
  s.run(600.0, [](const Script& x) { return in(x, MasterState::kMission); });
  EXPECT_EQ(s.engine->state(), MasterState::kMission);
  EXPECT_EQ(s.engine->aborted_takeoffs(), 0);  // a liftoff clears the count
  EXPECT_EQ(s.engine->flight_count(), 1);
}

// Before every takeoff the charge is checked: a pack at boot below the
// takeoff level is charged first.
TEST(Engine, AHalfEmptyPackAtBootIsChargedBeforeTheFirstTakeoff) {
  Script s(config());
  s.battery(3 * 3.82, 0.0);  // 50 % by the rest-voltage table
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  s.in.charger = aerie::msgs::ChargerStatus{};
  s.in.charger->state = aerie::msgs::ChargerState::kConstantCurrent;
  s.in.charger->current_a = 4.0;
  s.run(1.0);
  EXPECT_EQ(s.engine->state(), MasterState::kCharging);
  EXPECT_EQ(s.events(), (std::vector<std::string>{"charge_needed"}));
  EXPECT_NE(s.engine->events().front().detail.find("below the takeoff level"), std::string::npos);
  s.run(4000.0, [](const Script& x) { return in(x, MasterState::kTakeoff); });
  EXPECT_EQ(s.engine->state(), MasterState::kTakeoff);
  // 0.45 of 6.2 Ah at 4 A is 2511 s.
  EXPECT_NEAR(s.t, 2511.0, 10.0);
}

// A storage that takes no writes (a full disk) is a pre-flight failure: the
// flight in the air is not affected, but no takeoff starts on it.
TEST(Engine, AStorageThatFailsToWriteStopsTheTakeoffOnThePad) {
  const fs::path dir = fs::temp_directory_path() / ("aerie_full_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto storage = Storage::open((dir / "e.sqlite").string()).value();
  Script s(config(), storage.get());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  storage->simulate_full_disk(true);
  s.run(10.0, [](const Script& x) { return in(x, MasterState::kStandby); });
  EXPECT_EQ(s.engine->state(), MasterState::kStandby);
  EXPECT_FALSE(s.vehicle.armed);
  const auto& ev = s.engine->events();
  ASSERT_GE(ev.size(), 2u);
  EXPECT_EQ(ev.back().event, "takeoff_aborted");
  EXPECT_NE(ev.back().detail.find("database or disk is full"), std::string::npos)
      << ev.back().detail;
  storage->simulate_full_disk(false);  // space freed: the retry flies
  s.run(200.0, [](const Script& x) { return in(x, MasterState::kMission); });
  EXPECT_EQ(s.engine->state(), MasterState::kMission);
  EXPECT_EQ(std::count_if(ev.begin(), ev.end(),
                          [](const auto& e) { return e.event == "storage_failed"; }),
            1);
  storage.reset();
  fs::remove_all(dir);
}

TEST(Engine, HealthyMotorsThenReinitialiseClimbAndFlyTheMission) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1500.0, 1400.0, 1432.0};
  s.run(30.0, [](const Script& x) { return x.engine->state() == MasterState::kMission; });
  EXPECT_EQ(s.engine->state(), MasterState::kMission);
  EXPECT_EQ(s.vehicle.reinits, 1);
  EXPECT_TRUE(s.vehicle.armed);
  EXPECT_FALSE(s.vehicle.idle);
  EXPECT_EQ(s.engine->flight_count(), 1);
}

// The payload captures on the data trajectory only: not on the pad, not in
// the climb, not in the transfer to the mission's start, not on the way home.
TEST(Engine, ThePayloadCapturesOnlyWhileTheDataTrajectoryIsFlown) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1500.0, 1400.0, 1432.0};
  bool on_before_mission = false;
  s.run(40.0, [&](const Script& x) {
    on_before_mission = on_before_mission || (x.vehicle.payload && !in(x, MasterState::kMission));
    return in(x, MasterState::kMission);
  });
  EXPECT_FALSE(on_before_mission);
  ASSERT_TRUE(in(s, MasterState::kMission));
  EXPECT_FALSE(s.vehicle.payload);  // the transfer to the first point
  s.run(60.0, [](const Script& x) { return x.vehicle.payload; });
  EXPECT_TRUE(s.vehicle.payload);
  const double on_at = s.t;
  s.run(200.0, [](const Script& x) { return !x.vehicle.payload; });
  // Off when the line has been flown, and the state has moved on.
  EXPECT_NEAR(s.t - on_at, config().mission->duration(), 0.11);
  EXPECT_NE(s.engine->state(), MasterState::kMission);
}

TEST(Engine, AnEstimatorThatWillNotInitialiseIsRetriedThenTheTakeoffIsAborted) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  s.in.state.valid = false;
  s.in.health.initialised = s.in.health.valid = false;
  s.run(600.0,
        [](const Script& x) { return x.engine->state() != MasterState::kTakeoff && x.t > 1.0; });
  EXPECT_EQ(s.engine->state(), MasterState::kStandby);
  EXPECT_EQ(s.vehicle.reinits, 6);
  EXPECT_EQ(s.events().back(), "takeoff_aborted");
  EXPECT_NE(s.engine->events().back().detail.find("not_initialised"), std::string::npos)
      << s.engine->events().back().detail;
  // The check, the settling second, six waits of 10 s and five pauses of 10 s between them.
  EXPECT_NEAR(s.t, 2.5 + 1.0 + 6 * 10.0 + 5 * 10.0, 1.0);
  // The second attempt succeeds: the flight goes on.
  Script ok(config());
  ok.in.rpm = s.in.rpm;
  ok.in.state.valid = false;
  ok.in.health.initialised = ok.in.health.valid = false;
  ok.run(26.0);
  EXPECT_EQ(ok.vehicle.reinits, 2);
  ok.in.state.valid = true;
  ok.in.health.initialised = ok.in.health.valid = true;
  ok.run(60.0, [](const Script& x) { return x.engine->state() == MasterState::kMission; });
  EXPECT_EQ(ok.engine->state(), MasterState::kMission);
}

// The pre-flight check reads every health flag: an estimate that is valid
// but whose GPS is lost does not take off.
TEST(Engine, AnEstimatorHealthFlagKeepsTheVehicleOnThePad) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  s.in.health.gps_lost = true;
  s.run(600.0,
        [](const Script& x) { return x.engine->state() != MasterState::kTakeoff && x.t > 1.0; });
  EXPECT_EQ(s.engine->state(), MasterState::kStandby);
  EXPECT_NE(s.engine->events().back().detail.find("gps_lost"), std::string::npos);
  EXPECT_FALSE(s.vehicle.armed);
  s.in.health.gps_lost = false;
  s.run(s.t + 200.0, [](const Script& x) { return x.engine->state() == MasterState::kMission; });
  ASSERT_EQ(s.engine->state(), MasterState::kMission);
  ASSERT_EQ(s.engine->flights().size(), 1u);
  EXPECT_EQ(s.engine->flights()[0].takeoff_health, "");
}

// Into the mission, then the battery report the test writes decides.
Script in_mission(EngineConfig c = config()) {
  Script s(std::move(c));
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  s.run(30.0, [](const Script& x) { return x.engine->state() == MasterState::kMission; });
  EXPECT_EQ(s.engine->state(), MasterState::kMission);
  return s;
}

TEST(Engine, ASaggingPackIsCriticalOnlyAfterTwoSeconds) {
  Script s = in_mission();
  // A pack at rest 12.6 V sagging to 3.5 V per cell compensated: 25 A with
  // 0.3 V per cell more drop than the model explains.
  s.battery(3.0 * 3.5 - 25.0 * 0.045, 25.0);
  const double from = s.t;
  s.run(s.t + 10.0, [](const Script& x) { return x.engine->state() != MasterState::kMission; });
  EXPECT_EQ(s.engine->state(), MasterState::kEmergencyLanding);
  EXPECT_GE(s.t - from, 2.0);
  EXPECT_LT(s.t - from, 3.0);
  EXPECT_EQ(s.events().back(), "battery_critical");
}

// A wind the vehicle cannot fly against, in the mission: blown away from
// home it lands where it is (a return would fly into that wind); blown
// towards home it returns. Either way after the error has passed
// max_error_m and not closed for time_s.
TEST(Engine, APositionNotHeldInTheMissionReturnsOnlyWhenHomeIsDownwind) {
  const auto& hold = config().params.hold;
  for (const double dir : {1.0, -1.0}) {
    Script s = in_mission();
    s.in.reference.p_WB = Vector3d(30, 0, 3);
    const double from = s.t;
    constexpr double kDrift_mps = 2.0;
    while (s.t < from + 20.0 && s.engine->state() == MasterState::kMission) {
      s.in.state.p_WB = s.in.reference.p_WB + Vector3d(dir * kDrift_mps * (s.t - from), 0, 0);
      s.run(s.t + 0.05);
    }
    const double beyond_s = hold.max_error_m / kDrift_mps;
    EXPECT_NEAR(s.t - from, beyond_s + hold.time_s, 0.2) << "drift " << dir;
    if (dir > 0) {
      EXPECT_EQ(s.engine->state(), MasterState::kEmergencyLanding);
      EXPECT_EQ(s.events().back(), "position_not_held_home_upwind");
    } else {
      EXPECT_EQ(s.engine->state(), MasterState::kLanding);
      EXPECT_EQ(s.events().back(), "position_not_held");
    }
  }
}

// The geofence: leaving it on the mission ends the mission (return and
// land); one excursion is one event; leaving it again on the way home, once
// back inside for geofence_rearm_s, lands in place.
TEST(Engine, AGeofenceBreachReturnsFromTheMissionAndLandsInPlaceFromTheReturn) {
  EngineConfig c = config();
  auto fence = std::make_shared<aerie::guidance::Geofence>();
  fence->polygons.push_back({true, {{-10, -10}, {40, -10}, {40, 10}, {-10, 10}}});
  c.geofence = fence;
  Script s = in_mission(c);
  const Vector3d home(0, 0, 0.12);
  auto at = [&](double x, double y, double seconds) {
    s.in.state.p_WB = s.in.reference.p_WB = home + Vector3d(x, y, 3);  // tracked: held
    s.run(s.t + seconds);
  };
  at(20, 0, 1.0);
  EXPECT_EQ(s.engine->state(), MasterState::kMission);  // inside: nothing
  at(20, 12, 0.05);
  EXPECT_EQ(s.engine->state(), MasterState::kLanding);
  EXPECT_EQ(s.events().back(), "geofence_breach");
  EXPECT_NE(s.engine->events().back().detail.find("(20.0, 12.0) m from home"), std::string::npos);
  at(20, 13, 3.0);  // still out: the same excursion, no second event
  EXPECT_EQ(s.engine->state(), MasterState::kLanding);
  at(15, 5, c.params.geofence_rearm_s - 0.5);  // back inside, not yet long enough
  at(15, 12, 0.05);
  EXPECT_EQ(s.engine->state(), MasterState::kLanding);
  at(10, 5, c.params.geofence_rearm_s + 0.1);  // back inside long enough: re-armed
  at(10, 11, 0.05);
  EXPECT_EQ(s.engine->state(), MasterState::kEmergencyLanding);
  EXPECT_EQ(s.events().back(), "geofence_breach");
}

TEST(Engine, AnInvalidEstimateInTheAirHandsOverToTheEmergencyController) {
  Script s = in_mission();
  s.in.state.valid = false;
  const double from = s.t;
  s.run(s.t + 5.0, [](const Script& x) { return x.engine->state() != MasterState::kMission; });
  EXPECT_EQ(s.engine->state(), MasterState::kEmergencyControl);
  EXPECT_TRUE(s.vehicle.emergency);
  EXPECT_NEAR(s.t - from, 0.25, 0.051);  // state_lost_s
  // Touchdown is the controller's motors-off.
  s.vehicle.disarm();
  s.run(s.t + 1.0);
  EXPECT_EQ(s.engine->state(), MasterState::kLandedAway);
}

// Companion mode: the autopilot takes over in the air (its failsafe, an
// operator's mode change). The engine obeys: it commands nothing more, and
// once the autopilot has disarmed the flight ends away from the pad,
// waiting for a human, with the autopilot's words kept.
TEST(Engine, AnAutopilotThatTakesOverIsObeyedAndTheFlightEndsWaitingForAHuman) {
  Script s = in_mission();
  const size_t queued = s.vehicle.queue.size();
  s.in.autopilot_in_control = "the autopilot left OFFBOARD for AUTO.RTL: RC override";
  s.run(s.t + 0.1);
  EXPECT_EQ(s.engine->state(), MasterState::kAutopilotControl);
  ASSERT_FALSE(s.engine->events().empty());
  EXPECT_EQ(s.engine->events().back().event, "autopilot_took_over");
  EXPECT_EQ(s.engine->events().back().detail,
            "the autopilot left OFFBOARD for AUTO.RTL: RC override");
  EXPECT_TRUE(s.vehicle.armed) << "no disarm asked of a vehicle in the air";
  EXPECT_FALSE(s.vehicle.emergency);
  EXPECT_LE(s.vehicle.queue.size(), queued) << "nothing new to fly";
  s.run(s.t + 30.0);  // however long the autopilot takes
  EXPECT_EQ(s.engine->state(), MasterState::kAutopilotControl);
  s.vehicle.disarm();  // the autopilot has landed it and disarmed
  s.run(s.t + 0.2);
  EXPECT_EQ(s.engine->state(), MasterState::kLandedAway);
  ASSERT_FALSE(s.engine->flights().empty());
  EXPECT_EQ(s.engine->flights().back().outcome, "autopilot");
  s.run(s.t + 60.0);
  EXPECT_EQ(s.engine->state(), MasterState::kLandedAway) << "waits for a human";
}

// The pad estimate moved after the descent was planned (an estimator that
// was wrong when the pad was first seen): the line ends above the pad. The
// approach is aborted touchdown_timeout_s later, not hovered in for ever.
TEST(Engine, ADescentThatEndsWithoutATouchdownIsAbortedAndRetried) {
  Script s = in_mission();
  s.run(200.0, [](const Script& x) { return x.engine->state() == MasterState::kLanding; });
  ASSERT_EQ(s.engine->state(), MasterState::kLanding);
  // The pad in view and converged at the surveyed home; the vehicle over it.
  aerie::vision::PadFilter pad;
  for (int i = 0; i < 30; ++i) {
    aerie::vision::PadMeasurement m;
    m.t = s.in.t;
    m.covariance = Eigen::Matrix4d::Identity() * 1e-6;
    pad.update(m);
  }
  ASSERT_TRUE(pad.converged());
  s.in.pad = pad.estimate();
  s.in.last_tag_seen = Timestamp::from_seconds(1e6);  // seen at every step
  s.in.state.p_WB = Vector3d(0, 0, 2.12);             // never comes down: no touchdown
  s.in.thrust_mps2 = s.in.hover_thrust_mps2 = 9.8;    // ... and is not held by the ground
  double ended = -1.0;
  s.run(s.t + 120.0, [&](const Script& x) {
    const auto ev = x.events();
    const auto& q = x.vehicle.queue;
    if (ended < 0.0 && !q.empty() && q.front().label == "descent" && q.front().start_s >= 0.0)
      ended = q.front().start_s + q.front().duration_s;
    return std::find(ev.begin(), ev.end(), "approach_aborted") != ev.end();
  });
  ASSERT_GT(ended, 0.0) << "no descent was flown";
  const auto ev = s.events();
  ASSERT_NE(std::find(ev.begin(), ev.end(), "approach_aborted"), ev.end())
      << "events: " << testing::PrintToString(ev) << " at " << s.t << ", descent ended " << ended;
  EXPECT_NEAR(s.t - ended, config().params.landing.touchdown_timeout_s, 0.15);
  EXPECT_EQ(s.engine->state(), MasterState::kLanding);  // climbing back to try again
}

// The camera fails as the landing begins (no frames): a spiral search with a
// blind camera would fly past the pad unseen, so the vehicle holds for the
// frames instead. When they return it looks again and finds the pad without
// a search; if they never do, the landing fails after camera_wait_s.
TEST(Engine, ABlindCameraIsWaitedForRatherThanSearchedWith) {
  for (const bool returns : {true, false}) {
    Script s = in_mission();
    s.run(200.0, [](const Script& x) { return x.engine->state() == MasterState::kLanding; });
    ASSERT_EQ(s.engine->state(), MasterState::kLanding);
    const double wait_s = config().params.landing.camera_wait_s;
    double camera_on_at = -1.0;
    bool searched = false;
    s.run(s.t + 300.0, [&](const Script& x) {
      if (x.vehicle.camera && camera_on_at < 0.0) camera_on_at = x.t;
      for (const auto& e : x.vehicle.queue) searched = searched || e.label == "spiral search";
      // Blind for 40 s from the moment the camera is switched on.
      const bool back = returns && camera_on_at >= 0.0 && x.t > camera_on_at + 40.0;
      s.in.camera_on = x.vehicle.camera;
      s.in.camera_rate_hz = back ? 10.0 : 0.0;
      if (back && x.vehicle.camera) s.in.last_tag_seen = s.in.t;
      const auto ev = x.events();
      return std::find(ev.begin(), ev.end(), "pad_found") != ev.end() ||
             x.engine->state() != MasterState::kLanding;
    });
    ASSERT_GT(camera_on_at, 0.0);
    EXPECT_FALSE(searched) << "searched with a blind camera";
    const auto ev = s.events();
    if (returns) {
      EXPECT_EQ(ev.back(), "pad_found");
      EXPECT_NEAR(s.t - camera_on_at, 40.0, 0.15);
    } else {
      EXPECT_EQ(ev.back(), "landing_failed");
      EXPECT_NEAR(s.t - camera_on_at, wait_s, 0.15);
      EXPECT_NE(s.engine->state(), MasterState::kLanding);
    }
  }
}

TEST(Engine, NoChargeCurrentAfterTouchdownMeansAHopAndARelanding) {
  // Resume on the charger from storage, then give no current.
  const fs::path dir = fs::temp_directory_path() / ("aerie_engine_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto storage = Storage::open((dir / "e.sqlite").string()).value();
  ASSERT_TRUE(storage->save_state("charging", 0.0));
  ASSERT_TRUE(storage->save_flight_count(5));
  Script s(config(), storage.get());
  s.in.charger = aerie::msgs::ChargerStatus{};  // disconnected, 0 A
  s.run(30.0, [](const Script& x) { return x.engine->state() != MasterState::kCharging; });
  EXPECT_EQ(s.engine->state(), MasterState::kRelanding);
  // Resumed at the first step (0.05 s), failed once more than contact_timeout_s passed.
  EXPECT_NEAR(s.t, 10.1, 0.03);
  EXPECT_EQ(s.events(), (std::vector<std::string>{"resume", "charging_failed"}));
  EXPECT_EQ(s.engine->flight_count(), 5);  // a hop is not a flight
  // With current, the count (kept in storage) goes up to the take-off level.
  ASSERT_TRUE(storage->save_state("charging", 0.0));
  ASSERT_TRUE(storage->save_state_of_charge(0.90));
  Script d(config(), storage.get());
  d.in.charger = aerie::msgs::ChargerStatus{};
  d.in.charger->state = aerie::msgs::ChargerState::kConstantCurrent;
  d.in.charger->current_a = 4.0;
  d.run(3600.0, [](const Script& x) { return x.engine->state() != MasterState::kCharging; });
  EXPECT_EQ(d.engine->state(), MasterState::kTakeoff);
  // 0.05 of 6.2 Ah at 4 A is 279 s.
  EXPECT_NEAR(d.t, 279.0, 2.0);
  d.in.rpm = aerie::msgs::RpmSample{};
  d.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  d.run(d.t + 30.0, [](const Script& x) { return x.engine->flight_count() == 6; });
  EXPECT_EQ(d.engine->flight_count(), 6);  // counted at the liftoff
  storage.reset();
  fs::remove_all(dir);
}

// A half-empty pack on the charger, the motors healthy: the campaign's
// gates (pause, end) are exercised on the pad.
Script charging_script(EngineConfig c = config()) {
  Script s(std::move(c));
  s.battery(3 * 3.82, 0.0);  // 50 %
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  s.in.charger = aerie::msgs::ChargerStatus{};
  s.in.charger->state = aerie::msgs::ChargerState::kConstantCurrent;
  s.in.charger->current_a = 4.0;
  return s;
}

TEST(Engine, PausedTheVehicleWaitsChargedOnThePadAndResumedItTakesOff) {
  Script s = charging_script();
  s.engine->set_paused(true);
  s.run(4000.0);
  EXPECT_EQ(s.engine->state(), MasterState::kCharging);  // charged, waiting
  EXPECT_GE(s.engine->battery().soc(), 0.95);
  EXPECT_EQ(s.engine->next_flight_s(s.in.t), -1.0);
  s.engine->set_paused(false);
  s.run(4001.0);
  EXPECT_EQ(s.engine->state(), MasterState::kTakeoff);
  const auto ev = s.events();
  EXPECT_EQ(std::count(ev.begin(), ev.end(), "campaign_paused"), 1);
  EXPECT_EQ(std::count(ev.begin(), ev.end(), "campaign_resumed"), 1);
}

TEST(Engine, NotStartedTheVehicleDoesNotTakeOff) {
  Script s(config());
  s.in.rpm = aerie::msgs::RpmSample{};
  s.in.rpm->rpm = {1432.0, 1432.0, 1432.0, 1432.0};
  s.engine->set_paused(true);
  s.run(60.0);
  EXPECT_EQ(s.engine->state(), MasterState::kIdle);
  s.engine->set_paused(false);
  s.run(61.0);
  EXPECT_EQ(s.engine->state(), MasterState::kTakeoff);
}

TEST(Engine, TheEndCommandOnThePadWaitsUntilTheChargerSaysFull) {
  Script s = charging_script();
  s.run(10.0);
  s.engine->command_mission_end();
  s.run(4000.0, [](const Script& x) { return !in(x, MasterState::kCharging); });
  EXPECT_EQ(s.engine->state(), MasterState::kCharging);  // above the takeoff level, not full
  s.in.charger->state = aerie::msgs::ChargerState::kFull;
  s.in.charger->current_a = 0.0;
  s.run(4001.0);
  EXPECT_EQ(s.engine->state(), MasterState::kDone);
  EXPECT_EQ(s.events().back(), "mission_end_command");
}

TEST(Engine, TheTimeToTheNextFlightFollowsTheChargeRate) {
  Script s = charging_script();
  s.run(30.0);
  EXPECT_EQ(s.engine->next_flight_s(s.in.t), -1.0);  // the rate not known yet
  s.run(600.0);
  // 0.45 of 6.2 Ah at 4 A is 2511 s from the start.
  EXPECT_NEAR(s.engine->next_flight_s(s.in.t), 2511.0 - 600.0, 60.0);
}

TEST(Engine, ANewMissionIsFlownFromTheNextTakeoffAndRecordedWithTheFlight) {
  EngineConfig c = config();
  c.mission_name = "line";
  Script s = charging_script(c);
  MissionUpdate m;
  m.mission = c.planner.line(Vector3d(0, 0, 3), Vector3d(0, 30, 3), 1.0, 0.0);
  m.name = "other-line";
  m.version = 3;
  s.engine->set_mission(m);
  EXPECT_EQ(s.engine->mission_name(), "other-line");
  EXPECT_EQ(s.engine->mission_version(), 3);
  s.run(4000.0, [](const Script& x) { return x.engine->flight_count() == 1; });
  ASSERT_EQ(s.engine->flights().size(), 1u);
  EXPECT_EQ(s.engine->flights()[0].mission_name, "other-line");
  EXPECT_EQ(s.engine->flights()[0].mission_version, 3);
  const auto ev = s.events();
  EXPECT_NE(std::find(ev.begin(), ev.end(), "mission_adopted"), ev.end());
}

}  // namespace
