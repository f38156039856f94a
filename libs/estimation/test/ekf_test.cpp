#include "aerie/estimation/ekf.hpp"

#include <gtest/gtest.h>

namespace e = aerie::estimation;
using Eigen::Vector3d;

namespace {

e::Ekf at_rest() {
  e::Ekf f(9.81, e::ProcessNoise{});
  e::NavState x;
  x.p_WB = Vector3d(1, 2, 3);
  f.reset(x, e::Covariance::Identity() * 0.01);
  return f;
}

TEST(Ekf, PropagationAtRestKeepsTheStateAndGrowsTheCovariance) {
  e::Ekf f = at_rest();
  const double p0 = f.covariance()(e::idx::kV, e::idx::kV);
  for (int k = 0; k < 200; ++k) f.propagate(Vector3d::Zero(), Vector3d(0, 0, 9.81), 0.005);
  EXPECT_LT((f.state().p_WB - Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT(f.state().v_WB.norm(), 1e-12);
  EXPECT_GT(f.covariance()(e::idx::kV, e::idx::kV), p0);
  EXPECT_LT((f.covariance() - f.covariance().transpose()).norm(), 1e-12);
}

TEST(Ekf, PositionUpdateMovesTowardsTheMeasurementAndShrinksUncertainty) {
  e::Ekf f = at_rest();
  const double before = f.covariance()(0, 0);
  const auto r =
      f.update_gps_position(Vector3d(1.1, 2, 3), Eigen::Matrix3d::Identity() * 0.01, 16.0);
  EXPECT_TRUE(r.accepted);
  EXPECT_GT(f.state().p_WB.x(), 1.0);
  EXPECT_LT(f.covariance()(0, 0), before);
}

TEST(Ekf, GateRejectsAnOutlierWithoutTouchingTheState) {
  e::Ekf f = at_rest();
  const auto r =
      f.update_gps_position(Vector3d(50, 2, 3), Eigen::Matrix3d::Identity() * 0.01, 16.0);
  EXPECT_FALSE(r.accepted);
  EXPECT_GT(r.nis, 16.0);
  EXPECT_EQ(f.state().p_WB, Vector3d(1, 2, 3));
}

}  // namespace
