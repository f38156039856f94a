// The failure paths of the autonomy engine (paper §7), each its own scenario
// in config/scenarios/, flown in full SITL: EKF state, rendered camera frames
// through the landing vision, the simulator's truth only for scoring.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "aerie/autonomy/storage.hpp"
#include "aerie/runtime/autonomy_run.hpp"
#include "sitl_support.hpp"

namespace {

namespace fs = std::filesystem;
namespace rt = aerie::runtime;
namespace t = aerie::testing;

struct SitlRun {
  rt::AutonomyRunReport report;
  std::vector<std::string> events;  ///< event names, in order, without health warnings
};

SitlRun fly(const std::string& scenario_name, const std::string& storage_path = "") {
  const auto scenario =
      aerie::sim::load_scenario(t::config_file("scenarios/" + scenario_name + ".yaml"));
  EXPECT_TRUE(scenario) << scenario.error().message;
  const auto vehicle = rt::load_vehicle_config(scenario->vehicle_path).value();
  const auto mission = aerie::guidance::load_mission_file(scenario->mission_path).value();
  rt::AutonomyRunOptions o;
  o.duration_s = scenario->duration->seconds();
  o.storage_path = storage_path;
  auto r = rt::run_autonomy(vehicle, *scenario, mission, o);
  EXPECT_TRUE(r) << r.error().message;
  SitlRun run{std::move(r).value(), {}};
  for (const auto& e : run.report.events) {
    if (e.event.rfind("health:", 0) != 0) run.events.push_back(e.event);
  }
  return run;
}

int count(const std::vector<std::string>& v, const std::string& s) {
  return static_cast<int>(std::count(v.begin(), v.end(), s));
}

// A motor that fails its check every time is a persistent fault: each
// takeoff is aborted on the pad and retried after a back-off that doubles
// (60, 120, 240, 480, 960 s), and the sixth abort grounds the vehicle, with
// the reason in the event.
TEST(AutonomySitl, AMotorThatAlwaysFailsItsCheckGroundsTheVehicleAfterTheBackOffs) {
  const SitlRun r = fly("motor-check-fails");
  EXPECT_EQ(r.report.final_state, "grounded");
  EXPECT_EQ(count(r.events, "motor_check_failed"), 6);
  EXPECT_EQ(count(r.events, "takeoff_aborted"), 5);
  EXPECT_EQ(count(r.events, "retry_takeoff"), 5);
  ASSERT_EQ(r.events.back(), "takeoff_failed");
  const auto& failed = r.report.events.back();
  EXPECT_EQ(failed.to, "grounded");
  EXPECT_NE(failed.detail.find("persistent"), std::string::npos) << failed.detail;
  EXPECT_NE(failed.detail.find("motor 3"), std::string::npos) << failed.detail;
  ASSERT_TRUE(r.report.grounded_reason);
  EXPECT_EQ(*r.report.grounded_reason, failed.detail);
  // The vehicle never left the pad: no flight, no mission.
  EXPECT_TRUE(r.report.flights.empty());
  EXPECT_EQ(r.report.time_in_state_s.count("mission"), 0u);
  EXPECT_EQ(r.report.crashes, 0);
  // The back-offs: 60 + 120 + 240 + 480 + 960 s, plus six rounds of ten checks.
  EXPECT_GT(failed.t_s, 1860.0 + 6 * 10 * 1.5);
  EXPECT_LT(failed.t_s, 1860.0 + 6 * 10 * 3.0);
}

TEST(AutonomySitl, NoChargeCurrentMeansReLandThenReport) {
  const SitlRun r = fly("dusty-pad");
  EXPECT_EQ(r.report.final_state, "grounded");
  EXPECT_EQ(count(r.events, "charging_failed"), 3);  // the configured retries
  EXPECT_EQ(count(r.events, "charge_retries_exhausted"), 1);
  EXPECT_EQ(r.report.charge_failures, 4);
  // Each retry is a hop: relanding, then a touchdown on the pad again.
  int relandings = 0;
  for (const auto& e : r.report.events) {
    if (e.event == "touchdown" && e.from == "relanding") ++relandings;
  }
  EXPECT_EQ(relandings, 3);
  EXPECT_EQ(r.report.crashes, 0);
  ASSERT_EQ(r.report.flights.size(), 1u);
  EXPECT_EQ(r.report.flights[0].outcome, "pad");
}

TEST(AutonomySitl, PadNeverFoundMeansABoundedSearchThenALandingInPlace) {
  const SitlRun r = fly("pad-never-found");
  EXPECT_EQ(r.events, (std::vector<std::string>{"start", "liftoff", "takeoff_done", "mission_done",
                                                "pad_not_found", "touchdown"}));
  EXPECT_EQ(r.report.final_state, "landed_away");
  EXPECT_EQ(r.report.crashes, 0);
  EXPECT_EQ(r.report.searches, 1);
  ASSERT_EQ(r.report.flights.size(), 1u);
  const auto& f = r.report.flights[0];
  EXPECT_EQ(f.outcome, "emergency");
  // The spiral (12 m radius at 1 m/s) is bounded: it ended, with battery left.
  EXPECT_GT(f.engine.search_s, 60.0);
  EXPECT_LT(f.engine.search_s, 400.0);
  EXPECT_GT(f.engine.min_soc, 0.5);
}

// §4.2, last paragraph: a receiver off by metres, yet every landing on the
// surface -- the pad in the camera re-localises the vehicle.
TEST(AutonomySitl, GpsDriftedByMetresStillLandsOnThePad) {
  const SitlRun r = fly("gps-drift");
  EXPECT_EQ(r.report.crashes, 0);
  EXPECT_EQ(r.report.emergency_landings, 0);
  ASSERT_GE(r.report.flights.size(), 4u);
  EXPECT_EQ(r.report.landed_on_pad, static_cast<int>(r.report.flights.size()));
  double worst_gps = 0.0;
  for (const auto& f : r.report.flights) {
    ASSERT_TRUE(f.has_touchdown);
    worst_gps = std::max(worst_gps, f.gps_error_m);
    EXPECT_LT(f.error_m, 0.2) << "flight " << f.engine.number << ", GPS off by " << f.gps_error_m
                              << " m";
  }
  EXPECT_GT(worst_gps, 1.5) << "the scenario should put the receiver metres off";
}

TEST(AutonomySitl, EstimatorLossHandsOverToTheEmergencyLandingController) {
  const SitlRun r = fly("estimator-loss");
  EXPECT_EQ(r.events, (std::vector<std::string>{"start", "liftoff", "takeoff_done",
                                                "state_estimate_lost", "touchdown"}));
  EXPECT_EQ(r.report.final_state, "landed_away");
  EXPECT_EQ(r.report.crashes, 0) << r.report.crash_reason.value_or("");
  // Lost some time after the GPS went at 30 s; down within seconds (-2 m/s from 10 m).
  const auto& lost = *std::find_if(r.report.events.begin(), r.report.events.end(),
                                   [](const auto& e) { return e.event == "state_estimate_lost"; });
  EXPECT_EQ(lost.to, "emergency_control");
  EXPECT_GT(lost.t_s, 30.0);
  EXPECT_LT(r.report.events.back().t_s - lost.t_s, 15.0);
}

TEST(AutonomySitl, RestartMidChargeResumesFromStorage) {
  const fs::path dir = fs::temp_directory_path() / ("aerie_reset_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string db = (dir / "engine.sqlite").string();
  const SitlRun r = fly("computer-reset", db);
  // The reset at 200 s found the engine charging after flight 1.
  std::vector<std::string> seq;
  for (const auto& e : r.report.events) {
    if (e.event.rfind("health:", 0) != 0) seq.push_back(e.event + ":" + e.to);
  }
  const auto at = std::find(seq.begin(), seq.end(), "resume:charging");
  ASSERT_NE(at, seq.end());
  ASSERT_GT(at - seq.begin(), 0);
  ASSERT_LT(at + 1, seq.end());
  EXPECT_EQ(*(at - 1), "touchdown:charging");
  EXPECT_EQ(*(at + 1), "charging_complete:takeoff");
  EXPECT_EQ(std::count(seq.begin(), seq.end(), "resume:charging"), 1);
  // It kept charging (its charge count came from storage): no early takeoff.
  const auto& resume = *std::find_if(r.report.events.begin(), r.report.events.end(),
                                     [](const auto& e) { return e.event == "resume"; });
  const auto next = std::find_if(
      r.report.events.begin(), r.report.events.end(),
      [&](const auto& e) { return e.t_s > resume.t_s && e.event.rfind("health:", 0) != 0; });
  ASSERT_NE(next, r.report.events.end());
  EXPECT_GT(next->t_s - resume.t_s, 60.0);
  // Same flight count and home: flights go on numbered 2, 3, ... and land on the pad.
  ASSERT_GE(r.report.flights.size(), 3u);
  for (size_t i = 0; i < r.report.flights.size(); ++i) {
    EXPECT_EQ(r.report.flights[i].engine.number, static_cast<int>(i + 1));
  }
  EXPECT_EQ(r.report.engine_flight_count, static_cast<int>(r.report.flights.size()));
  EXPECT_EQ(r.report.landed_on_pad, static_cast<int>(r.report.flights.size()));
  EXPECT_EQ(r.report.crashes, 0);
  auto opened = aerie::autonomy::Storage::open(db);
  ASSERT_TRUE(opened);
  std::unique_ptr<aerie::autonomy::Storage> storage = std::move(opened).value();
  EXPECT_EQ(storage->flight_count().value(), r.report.engine_flight_count);
  const auto home = storage->home().value().value();
  const auto site =
      aerie::sim::load_scenario(t::config_file("scenarios/computer-reset.yaml")).value();
  EXPECT_LT(std::hypot(home.x() - site.pad.x_m, home.y() - site.pad.y_m), 1e-9);
  // Every event of both engines is in the log.
  EXPECT_EQ(storage->event_count().value(), static_cast<int>(r.report.events.size()));
  storage.reset();
  fs::remove_all(dir);
}

TEST(AutonomySitl, RestartInTheAirGoesHomeAndLands) {
  auto scenario =
      aerie::sim::load_scenario(t::config_file("scenarios/computer-reset.yaml")).value();
  ASSERT_EQ(scenario.faults.size(), 1u);
  scenario.faults[0].at_s = 40.0;  // in the mission of flight 1
  const auto vehicle = rt::load_vehicle_config(scenario.vehicle_path).value();
  const auto mission = aerie::guidance::load_mission_file(scenario.mission_path).value();
  rt::AutonomyRunOptions o;
  o.duration_s = 300.0;
  const auto r = rt::run_autonomy(vehicle, scenario, mission, o).value();
  std::vector<std::string> seq;
  for (const auto& e : r.events) {
    if (e.from != e.to) seq.push_back(e.event + ":" + e.to);
  }
  ASSERT_GE(seq.size(), 4u);
  EXPECT_EQ(seq[2], "resumed_in_flight:landing");
  EXPECT_EQ(seq[3], "touchdown:charging");
  ASSERT_EQ(r.flights.size(), 1u);
  EXPECT_EQ(r.flights[0].outcome, "pad");
  // The liftoff, seen by the engine before the reset (after the motor check).
  EXPECT_GT(r.flights[0].engine.takeoff_s, 0.0);
  EXPECT_LT(r.flights[0].engine.takeoff_s, 10.0);
  EXPECT_GT(r.flights[0].engine.mission_s, 0.0);
  EXPECT_EQ(r.crashes, 0);
}

TEST(AutonomySitl, SameScenarioAndSeedGiveTheSameRun) {
  const SitlRun a = fly("estimator-loss");
  const SitlRun b = fly("estimator-loss");
  ASSERT_EQ(a.report.events.size(), b.report.events.size());
  for (size_t i = 0; i < a.report.events.size(); ++i) {
    EXPECT_EQ(a.report.events[i].t_s, b.report.events[i].t_s);
    EXPECT_EQ(a.report.events[i].event, b.report.events[i].event);
  }
  ASSERT_EQ(a.report.flights.size(), b.report.flights.size());
  EXPECT_EQ(a.report.flights[0].touchdown_P, b.report.flights[0].touchdown_P);
}

}  // namespace
