#include "aerie/guidance/transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/core/random.hpp"
#include "aerie/geometry/rotation.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
using aerie::msgs::TrajectoryPoint;
using Eigen::Vector3d;

namespace {

g::VehicleLimits limits() {
  return g::testing::pelican_limits();
}

TrajectoryPoint state(Vector3d p, Vector3d v, Vector3d a, double yaw) {
  TrajectoryPoint s;
  s.p_WB = p;
  s.v_WB = v;
  s.a_WB = a;
  s.yaw = yaw;
  return s;
}

TEST(Transfer, MeetsBothEndStates) {
  TrajectoryPoint from = state({1, 2, 3}, {0.5, 0, -0.2}, {0.1, 0.2, 0}, 3.0);
  from.j_WB = {0.01, 0, 0};
  TrajectoryPoint to = state({5, -1, 8}, {0, 1, 0}, {0, 0, 0.3}, -3.0);
  to.s_WB = {0, 0.02, 0};
  const g::Trajectory t = g::make_transfer(from, to, 6.0);
  const TrajectoryPoint a = t.front(), b = t.back();
  EXPECT_LT((a.p_WB - from.p_WB).norm(), 1e-9);
  EXPECT_LT((a.j_WB - from.j_WB).norm(), 1e-9);
  EXPECT_LT((b.p_WB - to.p_WB).norm(), 1e-9);
  EXPECT_LT((b.v_WB - to.v_WB).norm(), 1e-9);
  EXPECT_LT((b.a_WB - to.a_WB).norm(), 1e-9);
  EXPECT_LT((b.s_WB - to.s_WB).norm(), 1e-9);
  // Yaw goes the short way across +-pi: from 3.0 to -3.0 is +0.283 rad.
  EXPECT_NEAR(aerie::geometry::wrap_angle(b.yaw - to.yaw), 0.0, 1e-9);
  EXPECT_LT(std::abs(aerie::geometry::wrap_angle(t.sample(3.0).yaw - 3.14)), 0.2);
}

TEST(Transfer, MinimumDurationIsFeasibleAndShortest) {
  aerie::Rng rng(4);
  const g::VehicleLimits l = limits();
  for (int trial = 0; trial < 20; ++trial) {
    const TrajectoryPoint from = state({0, 0, 5}, {rng.normal(0, 1), rng.normal(0, 1), 0},
                                       Vector3d::Zero(), rng.uniform(-3, 3));
    const TrajectoryPoint to = state({rng.normal(0, 10), rng.normal(0, 10), 5 + rng.normal(0, 2)},
                                     Vector3d::Zero(), Vector3d::Zero(), rng.uniform(-3, 3));
    auto T = g::min_transfer_duration(from, to, l);
    ASSERT_TRUE(T.ok()) << T.error().message;
    EXPECT_TRUE(g::check_limits(g::measure(g::make_transfer(from, to, *T), 1e-3), l).ok());
    // Noticeably shorter breaks a limit.
    EXPECT_FALSE(g::check_limits(g::measure(g::make_transfer(from, to, *T * 0.97), 1e-3), l).ok());
  }
}

TEST(Transfer, CheckLimitsNamesTheLimit) {
  const g::Trajectory t =
      g::make_transfer(state({0, 0, 5}, Vector3d::Zero(), Vector3d::Zero(), 0),
                       state({10, 0, 5}, Vector3d::Zero(), Vector3d::Zero(), 0), 1.0);
  const aerie::Status s = g::check_limits(g::measure(t), limits());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("above the vehicle limit"), std::string::npos);
}

}  // namespace

namespace {

TEST(Trajectory, TranslatedMovesEveryPieceAndKeepsDerivatives) {
  TrajectoryPoint a = state({0, 0, 5}, Vector3d(1, 0, 0), Vector3d::Zero(), 0.0);
  TrajectoryPoint b = state({4, 2, 6}, Vector3d::Zero(), Vector3d::Zero(), 0.5);
  const g::Trajectory t = g::make_transfer(a, b, 4.0);
  const g::Trajectory moved = t.translated(Vector3d(10, -3, 1));
  for (double s : {0.0, 1.3, 4.0}) {
    EXPECT_LT((moved.sample(s).p_WB - t.sample(s).p_WB - Vector3d(10, -3, 1)).norm(), 1e-12);
    EXPECT_LT((moved.sample(s).v_WB - t.sample(s).v_WB).norm(), 1e-12);
  }
}

}  // namespace
