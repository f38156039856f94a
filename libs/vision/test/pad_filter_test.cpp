#include "aerie/vision/pad_filter.hpp"

#include <gtest/gtest.h>

#include "aerie/core/random.hpp"
#include "aerie/geometry/rotation.hpp"

namespace v = aerie::vision;
namespace geo = aerie::geometry;
using Eigen::Vector3d;

namespace {

TEST(PadFilter, ConvergesAndItsVarianceShrinks) {
  v::PadFilterParams p;
  p.forgetting = 1.0;
  v::PadFilter f(p);
  aerie::Rng rng(3);
  const Vector3d truth(2.0, -1.0, 0.0);
  const double yaw = 0.7;
  double last_var = 1e9;
  for (int k = 0; k < 200; ++k) {
    v::PadMeasurement m;
    m.covariance = Eigen::Vector4d(0.05 * 0.05, 0.05 * 0.05, 0.1 * 0.1, 0.03 * 0.03).asDiagonal();
    m.p_WP = truth + Vector3d(rng.normal(0, 0.05), rng.normal(0, 0.05), rng.normal(0, 0.1));
    m.yaw = geo::wrap_angle(yaw + rng.normal(0, 0.03));
    f.update(m);
    const double var = f.covariance().trace();
    EXPECT_LE(var, last_var + 1e-15);
    last_var = var;
    if (k == 3) {
      EXPECT_FALSE(f.converged());
    }
  }
  EXPECT_TRUE(f.converged());
  EXPECT_LT((f.p_WP() - truth).head<2>().norm(), 0.02);
  EXPECT_NEAR(f.yaw(), yaw, 0.01);
  // With equal weights, RLS is the running mean: variance 0.05^2 / n.
  EXPECT_NEAR(f.covariance()(0, 0), 0.05 * 0.05 / 200, 1e-8);
}

TEST(PadFilter, WeighsMeasurementsByTheirVarianceAndWrapsYaw) {
  v::PadFilter f(v::PadFilterParams{1.0, 1, 1, 1});
  v::PadMeasurement a, b;
  a.covariance = Eigen::Matrix4d::Identity() * 1e-2;
  b.covariance = Eigen::Matrix4d::Identity() * 1e-4;
  a.p_WP = Vector3d(0, 0, 0);
  b.p_WP = Vector3d(1, 0, 0);
  a.yaw = 3.1;
  b.yaw = -3.1;  // across the wrap
  f.update(a);
  f.update(b);
  EXPECT_NEAR(f.p_WP().x(), 1.0 * 1e-2 / (1e-2 + 1e-4), 1e-9);
  EXPECT_GT(std::abs(f.yaw()), 3.1);  // stayed near pi, not near 0
}

// A pad fix moved the vehicle's estimate: the pad, measured from it, moves
// too, keeping its uncertainty; an empty filter has nothing to move.
TEST(PadFilter, ShiftMovesThePadWithTheVehicleEstimate) {
  v::PadFilter f(v::PadFilterParams{1.0, 1, 1, 1});
  f.shift(Vector3d(5, 5, 5));
  EXPECT_FALSE(f.initialised());
  v::PadMeasurement m;
  m.covariance = Eigen::Matrix4d::Identity() * 1e-4;
  m.p_WP = Vector3d(1.0, 2.0, 0.0);
  f.update(m);
  const Eigen::Matrix4d P = f.covariance();
  f.shift(Vector3d(-0.3, 0.2, 0.05));
  EXPECT_TRUE(f.p_WP().isApprox(Vector3d(0.7, 2.2, 0.05)));
  EXPECT_EQ(f.covariance(), P);
  // Later measurements, taken from the corrected estimate, agree with it.
  m.p_WP = Vector3d(0.7, 2.2, 0.05);
  f.update(m);
  EXPECT_TRUE(f.p_WP().isApprox(Vector3d(0.7, 2.2, 0.05)));
}

TEST(LandingAlignment, CameraLooksStraightDownAtTheLandingFrame) {
  // The default camera: optical axis down, image right = vehicle right.
  const Eigen::Matrix3d R_BC = (Eigen::Matrix3d() << 0, -1, 0, -1, 0, 0, 0, 0, -1).finished();
  const Eigen::Quaterniond q_BC(R_BC);
  const auto a = v::landing_alignment(Vector3d(3, 4, 0.05), 0.4, q_BC, 4.0);
  EXPECT_LT((a.p_WB - Vector3d(3, 4, 4.0)).norm(), 1e-12);  // p_align of the paper
  const Eigen::Quaterniond q_WC = a.q_WB * q_BC;
  EXPECT_LT((q_WC * Vector3d::UnitZ() - Vector3d(0, 0, -1)).norm(), 1e-12);  // looking down
  // Camera x along the pad's x (the 180-degree rotation about x).
  EXPECT_LT((q_WC * Vector3d::UnitX() - Vector3d(std::cos(0.4), std::sin(0.4), 0)).norm(), 1e-12);
  EXPECT_NEAR(geo::tilt_of(a.q_WB), 0.0, 1e-12);  // a level body for this camera
}

}  // namespace
