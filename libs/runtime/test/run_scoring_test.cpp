// The truth-based scoring of a run, flight by flight.

#include "aerie/runtime/run_scoring.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using aerie::autonomy::FlightRecord;
using aerie::runtime::landing_error_2sigma;
using aerie::runtime::RunScorer;
using Eigen::Vector2d;
using Eigen::Vector3d;

aerie::sim::PadParams pad() {
  aerie::sim::PadParams p;
  p.x_m = 10.0;
  p.y_m = -5.0;
  p.yaw_rad = M_PI / 2.0;  // the pad's x axis points north
  p.size_m = 0.9;
  return p;
}

FlightRecord flight(int n, const char* outcome) {
  FlightRecord f;
  f.number = n;
  f.takeoff_s = 10.0 * n;
  f.touchdown_s = 10.0 * n + 5.0;
  f.outcome = outcome;
  return f;
}

TEST(RunScoring, TouchdownsAreInThePadFrameAndJudgedAgainstItsSurface) {
  RunScorer s(pad());
  s.touchdown(1, Vector3d(10.0, -5.0 + 0.3, 0.1), 0.5);  // 0.3 m north: pad x = 0.3
  s.touchdown(2, Vector3d(10.0 + 0.5, -5.0, 0.1), 1.0);  // 0.5 m east: pad y = -0.5, off
  const auto a = s.score(flight(1, "pad"), false);
  EXPECT_EQ(a.outcome, "pad");
  EXPECT_NEAR(a.touchdown_P.x(), 0.3, 1e-12);
  EXPECT_NEAR(a.touchdown_P.y(), 0.0, 1e-12);
  EXPECT_NEAR(a.error_m, 0.3, 1e-12);
  EXPECT_EQ(a.gps_error_m, 0.5);
  const auto b = s.score(flight(2, "pad"), false);
  EXPECT_EQ(b.outcome, "off_pad");
  EXPECT_NEAR(b.touchdown_P.y(), -0.5, 1e-12);
  s.count(a);
  // One touchdown has no spread: no ellipse rather than a minor axis of 0.
  EXPECT_FALSE(s.tally().landing_error_2sigma_major_m);
  EXPECT_FALSE(s.tally().landing_error_2sigma_minor_m);
  s.count(b);
  const auto t = s.tally();
  EXPECT_EQ(t.landed_on_pad, 1);
  EXPECT_EQ(t.landed_off_pad, 1);
  // Second moments 0.045 and 0.125 about the landing point: 2 sqrt of each.
  ASSERT_TRUE(t.landing_error_2sigma_major_m && t.landing_error_2sigma_minor_m);
  EXPECT_NEAR(*t.landing_error_2sigma_major_m, 2.0 * std::sqrt(0.125), 1e-12);
  EXPECT_NEAR(*t.landing_error_2sigma_minor_m, 2.0 * std::sqrt(0.045), 1e-12);
}

TEST(RunScoring, NoTouchdownGivesNoEllipse) {
  EXPECT_FALSE(landing_error_2sigma({}));
  EXPECT_FALSE(landing_error_2sigma({Vector2d(0.1, 0.0)}));
  EXPECT_TRUE(landing_error_2sigma({Vector2d(0.1, 0.0), Vector2d(0.0, 0.1)}));
}

TEST(RunScoring, TheEllipsesMajorAxisPointsAlongTheSpread) {
  // Touchdowns on the line y = x, and a little beside it: the major axis is at 45 degrees.
  const auto e = landing_error_2sigma(
      {Vector2d(0.1, 0.1), Vector2d(-0.1, -0.1), Vector2d(0.01, -0.01), Vector2d(-0.2, -0.2)});
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->major_axis_deg, 45.0, 1e-9);
  EXPECT_GT(e->major_m, e->minor_m);
  // Along P's y axis: 90 degrees, not -90.
  const auto v = landing_error_2sigma({Vector2d(0.0, 0.3), Vector2d(0.0, -0.1)});
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->major_axis_deg, 90.0, 1e-9);
}

TEST(RunScoring, OnlyAFlightsFirstTouchdownCounts) {
  RunScorer s(pad());
  s.touchdown(3, Vector3d(10.1, -5.0, 0.1), 0.0);
  s.touchdown(3, Vector3d(12.0, -5.0, 0.1), 0.0);  // the hop's re-landing
  EXPECT_NEAR(s.score(flight(3, "pad"), false).error_m, 0.1, 1e-12);
}

TEST(RunScoring, CrashesEmergenciesAndFlightsCutByTheEnd) {
  RunScorer s(pad());
  EXPECT_EQ(s.score(flight(1, "pad"), true).outcome, "crash");
  EXPECT_EQ(s.score(flight(2, "emergency"), false).outcome, "emergency");
  const auto cut = s.score(flight(3, ""), false);
  EXPECT_EQ(cut.outcome, "aborted");
  EXPECT_FALSE(cut.has_touchdown);
}

TEST(RunScoring, AFlightContinuedAfterARestartIsOneFlight) {
  FlightRecord before = flight(4, "");
  before.mission_s = 30.0;
  before.min_soc = 0.8;
  before.takeoff_health = "";
  FlightRecord after = flight(4, "pad");
  after.takeoff_s = -1.0;  // the new engine did not see the takeoff
  after.mission_s = 0.0;
  after.min_soc = 0.7;
  const FlightRecord m = aerie::runtime::merge(before, after);
  EXPECT_EQ(m.takeoff_s, 40.0);
  EXPECT_EQ(m.mission_s, 30.0);
  EXPECT_EQ(m.min_soc, 0.7);
  EXPECT_EQ(m.outcome, "pad");
}

}  // namespace
