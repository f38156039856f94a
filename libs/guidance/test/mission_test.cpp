#include "aerie/guidance/mission.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "aerie/core/random.hpp"
#include "aerie/guidance/transfer.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
using aerie::msgs::TrajectoryPoint;
using Eigen::Vector3d;
using g::testing::distance_to_segment;
using g::testing::field_survey;
using g::testing::pelican_limits;
using g::testing::planner;

namespace {

g::Trajectory build(const g::MissionSpec& m) {
  auto t = g::build_mission_trajectory(m, pelican_limits(), planner());
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  return t.ok() ? std::move(t).value() : g::Trajectory{};
}

// A set of missions exercising corners of every angle, speed changes, climbs,
// hovers and the cyclic closing segment.
std::vector<g::MissionSpec> mission_zoo() {
  std::vector<g::MissionSpec> zoo{field_survey(), g::testing::tight_zigzag(),
                                  g::testing::short_u_turn()};
  g::MissionSpec zigzag;
  zigzag.name = "zigzag";
  zigzag.cruise_speed_mps = 2.5;
  zigzag.corner_tolerance_m = 2.0;
  zigzag.waypoints = {{{0, 0, 5}, 0, {}},    {{30, 5, 5}, 0, {}},   {{0, 10, 8}, 0, 1.0},
                      {{30, 15, 8}, 0, 4.0}, {{30, 40, 12}, 2, {}}, {{-10, 40, 3}, 0, {}}};
  zoo.push_back(zigzag);
  g::MissionSpec loop = field_survey();
  loop.name = "loop";
  loop.repeat = g::Repeat::kCyclic;
  loop.corner_tolerance_m = 2.0;
  zoo.push_back(loop);
  // Random missions: every one plans, sharp turns at speed within a tight
  // tolerance taken slower.
  aerie::Rng rng(21);
  int built = 0;
  for (int attempt = 0; attempt < 12; ++attempt) {
    g::MissionSpec r;
    r.name = "random-" + std::to_string(attempt);
    r.cruise_speed_mps = rng.uniform(0.5, 3.0);
    r.corner_tolerance_m = rng.uniform(0.3, 3.0);
    r.repeat = attempt % 3 == 0 ? g::Repeat::kCyclic : g::Repeat::kOnce;
    Vector3d p(0, 0, 10);
    for (int k = 0; k < 8; ++k) {
      g::Waypoint w;
      w.p_W = p;
      w.hover_s = rng.bernoulli(0.2) ? rng.uniform(0.5, 4.0) : 0.0;
      if (rng.bernoulli(0.3) && !(r.repeat == g::Repeat::kOnce && k == 7)) {
        w.speed_mps = rng.uniform(0.5, 3.0);
      }
      r.waypoints.push_back(w);
      p += Vector3d(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-3, 3));
      p.z() = std::clamp(p.z(), 3.0, 30.0);
    }
    if (g::build_mission_trajectory(r, pelican_limits(), planner()).ok()) {
      zoo.push_back(r);
      ++built;
    }
  }
  EXPECT_EQ(built, 12);
  return zoo;
}

std::vector<g::SlowedWaypoint> slowed_of(const g::MissionSpec& m) {
  std::vector<g::SlowedWaypoint> slowed;
  EXPECT_TRUE(g::build_mission_trajectory(m, pelican_limits(), planner(), &slowed).ok());
  return slowed;
}

TEST(Mission, ContinuousUpToSnapAtEveryJoint) {
  for (const auto& m : mission_zoo()) {
    const g::Trajectory t = build(m);
    const auto& pieces = t.pieces();
    ASSERT_GT(pieces.size(), 3u);
    for (size_t i = 1; i < pieces.size(); ++i) {
      const TrajectoryPoint l = g::Trajectory::evaluate(pieces[i - 1], pieces[i - 1].duration());
      const TrajectoryPoint r = g::Trajectory::evaluate(pieces[i], 0.0);
      EXPECT_LT((l.p_WB - r.p_WB).norm(), 1e-9) << m.name << " joint " << i;
      EXPECT_LT((l.v_WB - r.v_WB).norm(), 1e-9) << m.name << " joint " << i;
      EXPECT_LT((l.a_WB - r.a_WB).norm(), 1e-9) << m.name << " joint " << i;
      EXPECT_LT((l.j_WB - r.j_WB).norm(), 1e-9) << m.name << " joint " << i;
      EXPECT_LT((l.s_WB - r.s_WB).norm(), 1e-9) << m.name << " joint " << i;
      // Numerically, through the sampler: the change of every derivative across
      // the joint shrinks in proportion to the step (a jump would not shrink).
      const double tj = pieces[i].t0;
      auto jumps = [&](double eps) {
        const TrajectoryPoint a = t.sample(tj - eps), b = t.sample(tj + eps);
        return std::array<double, 5>{(a.p_WB - b.p_WB).norm(), (a.v_WB - b.v_WB).norm(),
                                     (a.a_WB - b.a_WB).norm(), (a.j_WB - b.j_WB).norm(),
                                     (a.s_WB - b.s_WB).norm()};
      };
      const auto coarse = jumps(1e-5), fine = jumps(1e-6);
      for (int order = 0; order < 5; ++order) {
        EXPECT_LE(fine[order], 0.2 * coarse[order] + 1e-9)
            << m.name << " joint " << i << " order " << order;
      }
    }
    // Starts and ends at rest.
    EXPECT_LT(t.front().v_WB.norm(), 1e-12);
    EXPECT_LT(t.back().v_WB.norm(), 1e-9);
    EXPECT_LT(t.back().a_WB.norm(), 1e-9);
  }
}

TEST(Mission, ConstantVelocityPartsAreStraightAndOnTheirSegment) {
  for (const auto& m : mission_zoo()) {
    const g::Trajectory t = build(m);
    const size_t n = m.waypoints.size();
    int cruises = 0;
    for (const auto& piece : t.pieces()) {
      if (piece.kind != g::PieceKind::kCruise) continue;
      ++cruises;
      const Vector3d a = m.waypoints[piece.waypoint].p_W;
      const Vector3d b = m.waypoints[(piece.waypoint + 1) % n].p_W;
      // The commanded speed, or the lower one a short segment is flown at.
      double speed = m.waypoints[piece.waypoint].speed_mps.value_or(m.cruise_speed_mps);
      for (const g::SlowedWaypoint& s : slowed_of(m)) {
        if (s.waypoint == piece.waypoint && s.reason == g::SlowReason::kShortSegment)
          speed = s.to_mps;
      }
      for (int k = 0; k <= 50; ++k) {
        const TrajectoryPoint p = g::Trajectory::evaluate(piece, piece.duration() * k / 50);
        EXPECT_LT(distance_to_segment(p.p_WB, a, b), 1e-3) << m.name;
        EXPECT_NEAR(p.v_WB.norm(), speed, 1e-9);
        EXPECT_LT(p.a_WB.norm(), 1e-12);
      }
    }
    EXPECT_GT(cruises, 0) << m.name;
  }
}

// Longest stretch of time (sampled every 1 ms) spent within 1 cm of w.
double time_near(const g::Trajectory& t, const Vector3d& w, double radius) {
  double best = 0.0, run = 0.0;
  const double dt = 1e-3;
  for (double s = 0.0; s <= t.duration(); s += dt) {
    if ((t.sample(s).p_WB - w).norm() < radius) {
      run += dt;
      best = std::max(best, run);
    } else {
      run = 0.0;
    }
  }
  return best;
}

double closest_approach(const g::Trajectory& t, const Vector3d& w) {
  double best = 1e9;
  for (double s = 0.0; s <= t.duration(); s += 1e-3)
    best = std::min(best, (t.sample(s).p_WB - w).norm());
  return best;
}

TEST(Mission, StopsOnFirstLastAndHoverWaypointsAndCutsOthersWithinTolerance) {
  for (const auto& m : mission_zoo()) {
    const g::Trajectory t = build(m);
    const size_t n = m.waypoints.size();
    const bool cyclic = m.repeat == g::Repeat::kCyclic;
    EXPECT_LT((t.front().p_WB - m.waypoints.front().p_W).norm(), 1e-9);
    const Vector3d end = cyclic ? m.waypoints.front().p_W : m.waypoints.back().p_W;
    EXPECT_LT((t.back().p_WB - end).norm(), 1e-9);
    for (size_t k = 0; k < n; ++k) {
      const auto& w = m.waypoints[k];
      const auto slowed = slowed_of(m);
      const bool stopped = std::any_of(slowed.begin(), slowed.end(), [&](const auto& s) {
        return s.waypoint == static_cast<int>(k) && s.reason == g::SlowReason::kStop;
      });
      const bool stop = k == 0 || (k == n - 1 && !cyclic) || w.hover_s > 0.0 || stopped;
      if (stop) {
        EXPECT_LT(closest_approach(t, w.p_W), 0.01) << m.name << " waypoint " << k;
        // Held within 1 cm for the requested time (plus the slow final approach).
        EXPECT_GE(time_near(t, w.p_W, 0.01) + 1e-3, w.hover_s) << m.name << " waypoint " << k;
      } else {
        const double d = closest_approach(t, w.p_W);
        EXPECT_LE(d, m.corner_tolerance_m + 1e-3) << m.name << " waypoint " << k;
      }
    }
    // Hover pieces sit exactly on their waypoint for exactly hover_s.
    for (const auto& piece : t.pieces()) {
      if (piece.kind != g::PieceKind::kHover) continue;
      const auto& w = m.waypoints[piece.waypoint];
      EXPECT_DOUBLE_EQ(piece.duration(), w.hover_s);
      EXPECT_LT((g::Trajectory::evaluate(piece, 0.5 * w.hover_s).p_WB - w.p_W).norm(), 1e-9);
    }
  }
}

TEST(Mission, TightToleranceIsUsedAndRespected) {
  g::MissionSpec m = field_survey();
  for (double tol : {0.5, 1.0, 3.0}) {
    m.corner_tolerance_m = tol;
    const g::Trajectory t = build(m);
    const double d = closest_approach(t, m.waypoints[1].p_W);
    EXPECT_LE(d, tol + 1e-3);
    EXPECT_GT(d, 0.0);
  }
}

TEST(Mission, NeverExceedsVehicleLimits) {
  const g::VehicleLimits l = pelican_limits();
  for (const auto& m : mission_zoo()) {
    const g::TrajectoryStats s = g::measure(build(m), 1e-3);
    EXPECT_LE(s.max_speed_mps, l.max_speed_mps) << m.name;
    EXPECT_LE(s.max_accel_mps2, l.max_accel_mps2) << m.name;
    EXPECT_LE(s.max_jerk_mps3, l.max_jerk_mps3) << m.name;
    EXPECT_LE(s.max_tilt_rad, l.max_tilt_rad) << m.name;
  }
}

TEST(Mission, StaysWithinLimitsWhenLimitsBind) {
  // Tight limits force the planner off its nominal acceleration onto the limits.
  g::VehicleLimits l = pelican_limits();
  l.max_accel_mps2 = 0.8;
  l.max_jerk_mps3 = 0.5;
  l.max_tilt_rad = aerie::geometry::deg_to_rad(4.0);
  g::MissionSpec m = field_survey();
  m.corner_tolerance_m = 4.0;
  auto t = g::build_mission_trajectory(m, l, g::PlannerParams{0.8, 0.5});
  ASSERT_TRUE(t.ok()) << t.error().message;
  const g::TrajectoryStats s = g::measure(*t, 1e-3);
  EXPECT_LE(s.max_accel_mps2, l.max_accel_mps2);
  EXPECT_LE(s.max_jerk_mps3, l.max_jerk_mps3);
  EXPECT_LE(s.max_tilt_rad, l.max_tilt_rad);
  EXPECT_GT(s.max_tilt_rad, 0.9 * l.max_tilt_rad);  // the tilt limit is what binds
}

TEST(Mission, CyclicLapClosesOnTheFirstWaypoint) {
  g::MissionSpec m = field_survey();
  m.repeat = g::Repeat::kCyclic;
  const g::Trajectory t = build(m);
  const g::Trajectory once = build(field_survey());
  EXPECT_GT(t.duration(), once.duration());
  EXPECT_LT((t.back().p_WB - t.front().p_WB).norm(), 1e-9);
  // The closing segment (waypoint 3 -> 0) is flown.
  EXPECT_LT(closest_approach(t, Vector3d(0, 10, 10)), 1e-3);
}

TEST(Mission, RejectsInvalidMissions) {
  auto error_of = [](const g::MissionSpec& m, const g::VehicleLimits& l = pelican_limits()) {
    auto t = g::build_mission_trajectory(m, l, planner());
    return t.ok() ? std::string("ok") : t.error().message;
  };
  g::MissionSpec m = field_survey();
  m.waypoints.resize(1);
  EXPECT_EQ(error_of(m), "waypoints: a mission needs at least 2 waypoints, got 1");
  m = field_survey();
  m.waypoints[2].p_W = m.waypoints[1].p_W;
  EXPECT_EQ(error_of(m), "waypoints[2].p: waypoint repeats the one before it");
  m = field_survey();
  m.waypoints[1].speed_mps = 0.0;
  EXPECT_EQ(error_of(m), "waypoints[1].speed_mps: speed must be > 0");
  m = field_survey();
  m.waypoints[3].p_W.z() = 0.2;
  EXPECT_EQ(error_of(m), "waypoints[3].p: waypoint altitude 0.2 m is below the minimum of 0.5 m");
  m = field_survey();
  m.cruise_speed_mps = 6.0;
  EXPECT_EQ(error_of(m), "waypoints[0]: segment speed 6 m/s exceeds the vehicle limit of 5 m/s");
}

TEST(Mission, IsRejectedOnlyWhenNoSpeedFliesIt) {
  // A 1 mm corner tolerance and a 0.3 m first segment at 2 m/s had been
  // refused; both fly slower now.
  g::MissionSpec m = field_survey();
  m.corner_tolerance_m = 0.001;
  std::vector<g::SlowedWaypoint> slowed;
  auto t = g::build_mission_trajectory(m, pelican_limits(), planner(), &slowed);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_LE(closest_approach(*t, m.waypoints[1].p_W), 0.001 + 1e-4);
  ASSERT_FALSE(slowed.empty());
  EXPECT_EQ(slowed.front().waypoint, 1);

  m = field_survey();
  m.waypoints[1].p_W = Vector3d(0.3, 0, 10);
  t = g::build_mission_trajectory(m, pelican_limits(), planner(), &slowed);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_FALSE(slowed.empty());
  EXPECT_EQ(slowed.front().waypoint, 0);
  EXPECT_EQ(slowed.front().reason, g::SlowReason::kShortSegment);
  EXPECT_EQ(slowed.front().from_mps, 2.0);
  EXPECT_LT(slowed.front().to_mps, 2.0);
  EXPECT_GT(slowed.front().to_mps, 0.0);
}

}  // namespace
