#include "aerie/guidance/spiral_search.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/guidance/transfer.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
using Eigen::Vector3d;

namespace {

g::SpiralSearchParams params() {
  g::SpiralSearchParams p;
  p.altitude_m = 6.0;
  // 480 px side of a ~100-degree lens: about 75 degrees across the narrow axis.
  p.footprint_m = g::camera_footprint_m(p.altitude_m, aerie::geometry::deg_to_rad(75.0));
  p.overlap = 0.3;
  p.max_radius_m = 20.0;
  p.speed_mps = 1.5;
  return p;
}

TEST(SpiralSearch, SquareSpiralWithFootprintSpacing) {
  const g::SpiralSearchParams p = params();
  const Vector3d c(3, -2, 0.1);
  const auto w = g::spiral_waypoints(c, p);
  const double d = g::spiral_spacing_m(p);
  EXPECT_NEAR(d, p.footprint_m * 0.7, 1e-12);
  ASSERT_GE(w.size(), 9u);
  EXPECT_LT((w[0] - (c + Vector3d(0, 0, 6))).norm(), 1e-12);
  for (size_t k = 1; k < w.size(); ++k) {
    const Vector3d leg = w[k] - w[k - 1];
    EXPECT_NEAR(leg.z(), 0.0, 1e-12);
    // Legs alternate east, north, west, south with lengths 1,1,2,2,3,3... spacings.
    const double expected_len = static_cast<double>((k - 1) / 2 + 1) * d;
    EXPECT_NEAR(leg.norm(), expected_len, 1e-9);
    if (k >= 2) {
      const Vector3d prev = w[k - 1] - w[k - 2];
      EXPECT_NEAR(prev.normalized().cross(leg.normalized()).z(), 1.0, 1e-12);  // turns left
    }
  }
}

TEST(SpiralSearch, CoversTheSearchSquareWithOverlap) {
  const g::SpiralSearchParams p = params();
  const Vector3d c(0, 0, 0);
  auto traj =
      g::build_spiral_search(c, 0.0, p, g::testing::pelican_limits(), g::testing::planner());
  ASSERT_TRUE(traj.ok()) << traj.error().message;
  // Every ground point of the square is seen: within half a footprint (the
  // camera's square view, Chebyshev distance) of some sampled vehicle position.
  std::vector<Vector3d> path;
  for (double t = 0; t <= traj->duration(); t += 0.2) path.push_back(traj->sample(t).p_WB);
  for (double x = -p.max_radius_m; x <= p.max_radius_m; x += 1.0) {
    for (double y = -p.max_radius_m; y <= p.max_radius_m; y += 1.0) {
      double best = 1e9;
      for (const auto& q : path)
        best = std::min(best, std::max(std::abs(q.x() - x), std::abs(q.y() - y)));
      ASSERT_LE(best, 0.5 * p.footprint_m) << "unseen ground at " << x << ", " << y;
    }
  }
  // Consecutive parallel passes are closer than the footprint: they overlap.
  EXPECT_LT(g::spiral_spacing_m(p), p.footprint_m);
  const g::TrajectoryStats s = g::measure(*traj, 0.01);
  EXPECT_TRUE(g::check_limits(s, g::testing::pelican_limits()).ok());
  EXPECT_LE(s.max_speed_mps, p.speed_mps + 1e-9);
}

TEST(SpiralSearch, RejectsBadParameters) {
  g::SpiralSearchParams p = params();
  p.overlap = 1.0;
  EXPECT_FALSE(g::build_spiral_search(Vector3d::Zero(), 0.0, p, g::testing::pelican_limits(),
                                      g::testing::planner())
                   .ok());
}

}  // namespace
