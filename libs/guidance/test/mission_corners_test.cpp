// Corners that do not fit at the commanded speed (docs/mission-file.md,
// "Corner speeds"): taken slower along the straight lines, or stopped on.
#include <gtest/gtest.h>

#include <algorithm>

#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/transfer.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
using aerie::msgs::TrajectoryPoint;
using Eigen::Vector3d;
using g::testing::pelican_limits;
using g::testing::planner;

namespace {

struct Planned {
  g::Trajectory trajectory;
  std::vector<g::SlowedWaypoint> slowed;
};

Planned plan(const g::MissionSpec& m) {
  Planned p;
  auto t = g::build_mission_trajectory(m, pelican_limits(), planner(), &p.slowed);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  if (t.ok()) p.trajectory = std::move(t).value();
  return p;
}

// Distance from x to the infinite line through a and b.
double distance_to_line(const Vector3d& x, const Vector3d& a, const Vector3d& b) {
  const Vector3d u = (b - a).normalized();
  return ((x - a) - (x - a).dot(u) * u).norm();
}

std::vector<g::Piece> pieces_of(const g::Trajectory& t, int waypoint) {
  std::vector<g::Piece> out;
  for (const g::Piece& p : t.pieces()) {
    if (p.waypoint == waypoint && p.kind == g::PieceKind::kTransfer) out.push_back(p);
  }
  return out;
}

TEST(MissionCorners, TheExampleMissionNeedsNoSlowing) {
  // The fixture of the guidance tests (the example mission) needs no slowing.
  EXPECT_TRUE(plan(g::testing::field_survey()).slowed.empty());
}

TEST(MissionCorners, ACornerThatDoesNotFitIsTakenAtTheHighestSpeedThatFits) {
  const g::MissionSpec m = g::testing::tight_zigzag();
  const Planned p = plan(m);
  ASSERT_EQ(p.slowed.size(), 6u);  // every corner
  for (const g::SlowedWaypoint& s : p.slowed) {
    SCOPED_TRACE("waypoint " + std::to_string(s.waypoint));
    EXPECT_EQ(s.reason, g::SlowReason::kCorner);
    EXPECT_EQ(s.from_mps, 2.5);
    EXPECT_GT(s.to_mps, 0.5);
    EXPECT_LT(s.to_mps, 2.5);
    const auto& w = m.waypoints;
    const Vector3d before = w[s.waypoint - 1].p_W, at = w[s.waypoint].p_W,
                   after = w[s.waypoint + 1].p_W;
    // Slow down along the incoming line, cut the corner, speed up along the
    // outgoing line.
    const std::vector<g::Piece> pieces = pieces_of(p.trajectory, s.waypoint);
    ASSERT_EQ(pieces.size(), 3u);
    double span_in = 0.0, span_out = 0.0, closest = 1e9;
    for (int k = 0; k <= 200; ++k) {
      const double f = k / 200.0;
      const TrajectoryPoint down = g::Trajectory::evaluate(pieces[0], f * pieces[0].duration());
      const TrajectoryPoint up = g::Trajectory::evaluate(pieces[2], f * pieces[2].duration());
      const TrajectoryPoint cut = g::Trajectory::evaluate(pieces[1], f * pieces[1].duration());
      EXPECT_LT(distance_to_line(down.p_WB, before, at), 1e-9);
      EXPECT_LT(distance_to_line(up.p_WB, at, after), 1e-9);
      EXPECT_LE(cut.v_WB.norm(), s.to_mps * (1 + 1e-9));
      span_in = std::max(span_in, (down.p_WB - at).norm());
      span_out = std::max(span_out, (up.p_WB - at).norm());
      closest = std::min(closest, (cut.p_WB - at).norm());
    }
    EXPECT_NEAR(g::Trajectory::evaluate(pieces[0], 0.0).v_WB.norm(), 2.5, 1e-9);
    EXPECT_NEAR(g::Trajectory::evaluate(pieces[1], 0.0).v_WB.norm(), s.to_mps, 1e-9);
    EXPECT_NEAR(g::Trajectory::evaluate(pieces[2], pieces[2].duration()).v_WB.norm(), 2.5, 1e-9);
    EXPECT_LE(closest, m.corner_tolerance_m + 1e-6);
    // Each corner keeps to its half of each segment.
    EXPECT_LE(span_in, 0.5 * (at - before).norm() + 1e-6);
    EXPECT_LE(span_out, 0.5 * (after - at).norm() + 1e-6);
    // Highest: at a slightly higher speed something would break, so the
    // corner uses its whole tolerance or a whole half segment.
    const bool tolerance_binds = closest > 0.99 * m.corner_tolerance_m;
    const bool room_binds = std::max(span_in / (0.5 * (at - before).norm()),
                                     span_out / (0.5 * (after - at).norm())) > 0.99;
    EXPECT_TRUE(tolerance_binds || room_binds) << closest << " " << span_in << " " << span_out;
  }
  const g::TrajectoryStats stats = g::measure(p.trajectory, 1e-3);
  EXPECT_LE(stats.max_accel_mps2, pelican_limits().max_accel_mps2);
  EXPECT_LE(stats.max_jerk_mps3, pelican_limits().max_jerk_mps3);
  EXPECT_LE(stats.max_tilt_rad, pelican_limits().max_tilt_rad);
}

TEST(MissionCorners, SlowingDownOnlyWhereNeeded) {
  // At 1.5 m/s the same zigzag's corners fit: nothing is slowed.
  g::MissionSpec m = g::testing::tight_zigzag();
  m.cruise_speed_mps = 1.5;
  EXPECT_TRUE(plan(m).slowed.empty());
  // A looser tolerance alone does not help: the 6 m segments are the limit.
  m = g::testing::tight_zigzag();
  m.corner_tolerance_m = 5.0;
  EXPECT_EQ(plan(m).slowed.size(), 6u);
}

TEST(MissionCorners, ACornerNoSpeedFitsBecomesAStopAndAShortSegmentIsFlownSlower) {
  const g::MissionSpec m = g::testing::short_u_turn();
  const Planned p = plan(m);
  auto has = [&](int wp, g::SlowReason r) {
    return std::any_of(p.slowed.begin(), p.slowed.end(),
                       [&](const auto& s) { return s.waypoint == wp && s.reason == r; });
  };
  EXPECT_TRUE(has(1, g::SlowReason::kStop));
  EXPECT_TRUE(has(2, g::SlowReason::kStop));
  EXPECT_TRUE(has(1, g::SlowReason::kShortSegment));
  // Both corners are stopped on.
  for (int wp : {1, 2}) {
    double closest = 1e9;
    for (double t = 0; t <= p.trajectory.duration(); t += 1e-3) {
      closest = std::min(closest, (p.trajectory.sample(t).p_WB - m.waypoints[wp].p_W).norm());
    }
    EXPECT_LT(closest, 1e-3) << "waypoint " << wp;
  }
  // The cross segment is flown no faster than reported.
  const auto short_segment = std::find_if(p.slowed.begin(), p.slowed.end(), [](const auto& s) {
    return s.reason == g::SlowReason::kShortSegment;
  });
  ASSERT_NE(short_segment, p.slowed.end());
  EXPECT_LT(short_segment->to_mps, 1.5);
  for (const g::Piece& piece : p.trajectory.pieces()) {
    if (piece.waypoint != 1 && !(piece.waypoint == 2 && piece.kind == g::PieceKind::kTransfer))
      continue;
    for (int k = 0; k <= 50; ++k) {
      const TrajectoryPoint x = g::Trajectory::evaluate(piece, piece.duration() * k / 50.0);
      if (x.p_WB.y() > 1e-6 && x.p_WB.y() < 0.5 - 1e-6) {
        EXPECT_LE(x.v_WB.norm(), short_segment->to_mps * (1 + 1e-9));
      }
    }
  }
}

TEST(MissionCorners, ASegmentFasterThanTheVehicleIsStillRefused) {
  g::MissionSpec m = g::testing::tight_zigzag();
  m.cruise_speed_mps = 6.0;
  auto t = g::build_mission_trajectory(m, pelican_limits(), planner());
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message,
            "waypoints[0]: segment speed 6 m/s exceeds the vehicle limit of 5 m/s");
}

}  // namespace
