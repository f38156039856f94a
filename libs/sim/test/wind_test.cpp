#include "aerie/sim/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using aerie::Rng;
using aerie::sim::WindField;
using aerie::sim::WindParams;

TEST(Wind, MeanSpeedAndRandomWalkDirection) {
  WindParams p;
  p.mean_speed_mps = 30.0 / 3.6;
  p.turbulence = 0.0;
  p.direction_walk_radps = 0.05;
  // Direction after T seconds has spread sigma sqrt(T) across many runs.
  const double T = 100.0;
  double s2 = 0.0;
  const int runs = 400;
  for (int r = 0; r < runs; ++r) {
    WindField w(p, Rng(100 + r));
    for (int k = 0; k < 100; ++k) w.step(1.0);
    EXPECT_NEAR(w.velocity_W().norm(), p.mean_speed_mps, 1e-12);
    s2 += w.direction_rad() * w.direction_rad();
  }
  EXPECT_NEAR(std::sqrt(s2 / runs) / (p.direction_walk_radps * std::sqrt(T)), 1.0, 0.1);
}

TEST(Wind, TurbulenceFollowsTheDrydenIntensitiesAndScalesWithTheKnob) {
  WindParams p;
  p.mean_speed_mps = 10.0;
  p.direction_walk_radps = 0.0;
  p.turbulence = 1.0;
  WindField w(p, Rng(5));
  // Low-altitude Dryden at 10 m: sigma_w = 0.1 W, sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4.
  EXPECT_NEAR(w.sigma_uvw().z(), 1.0, 1e-12);
  EXPECT_NEAR(w.sigma_uvw().x(), 1.0 / std::pow(0.177 + 0.000823 * 32.8084, 0.4), 1e-9);
  double su = 0, sv = 0, sw = 0;
  const int n = 400000;
  for (int k = 0; k < n; ++k) {
    w.step(0.05);
    const Eigen::Vector3d v = w.velocity_W();
    su += (v.x() - 10.0) * (v.x() - 10.0);
    sv += v.y() * v.y();
    sw += v.z() * v.z();
  }
  EXPECT_NEAR(std::sqrt(su / n) / w.sigma_uvw().x(), 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(sv / n) / w.sigma_uvw().y(), 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(sw / n) / w.sigma_uvw().z(), 1.0, 0.1);

  p.turbulence = 0.0;
  WindField calm(p, Rng(5));
  calm.step(1.0);
  EXPECT_NEAR((calm.velocity_W() - Eigen::Vector3d(10, 0, 0)).norm(), 0.0, 1e-12);
  calm.set_gust(Eigen::Vector3d(0, 3, 0));
  EXPECT_NEAR(calm.velocity_W().y(), 3.0, 1e-12);
}

// The weather of a long run: the mean speed and turbulence follow the
// schedule, linearly between its points, the last one held.
TEST(Wind, TheScheduleSetsTheMeanSpeedAndTurbulenceOverTheRun) {
  WindParams p;
  p.mean_speed_mps = 2.0;
  p.turbulence = 0.0;
  p.direction_walk_radps = 0.0;
  p.schedule = {{3600.0, 4.0, 0.0}, {7200.0, 8.0, 1.0}};
  WindField w(p, Rng(1));
  double t = 0.0;
  const auto run_to = [&](double until) {
    for (; t < until - 1e-9; t += 1.0) w.step(1.0);
  };
  run_to(1800.0);
  EXPECT_DOUBLE_EQ(w.mean_speed_mps(), 2.0);  // before the first point
  run_to(5400.0);
  EXPECT_NEAR(w.mean_speed_mps(), 6.0, 1e-9);  // halfway between the points
  EXPECT_NEAR(w.sigma_uvw().z(), 0.1 * 6.0 * 0.5, 1e-9);
  run_to(20000.0);
  EXPECT_DOUBLE_EQ(w.mean_speed_mps(), 8.0);  // the last point held
  EXPECT_NEAR(w.sigma_uvw().z(), 0.8, 1e-9);
}

}  // namespace
