#include <gtest/gtest.h>

#include "aerie/core/random.hpp"
#include "aerie/geometry/frames.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/geometry/rotation.hpp"

namespace g = aerie::geometry;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

Vector3d random_vector(aerie::Rng& rng, double scale) {
  return {rng.normal(0, scale), rng.normal(0, scale), rng.normal(0, scale)};
}

TEST(Geometry, ExpLogRoundTrip) {
  aerie::Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    Vector3d phi = random_vector(rng, 1.0);
    if (phi.norm() > 3.1) phi *= 3.1 / phi.norm();
    EXPECT_LT((g::quat_log(g::quat_exp(phi)) - phi).norm(), 1e-12);
  }
  EXPECT_LT((g::quat_log(g::quat_exp(Vector3d(1e-14, 0, 0))) - Vector3d(1e-14, 0, 0)).norm(),
            1e-20);
}

TEST(Geometry, SkewVeeAndEuler) {
  const Vector3d a(1, 2, 3), b(-4, 5, 0.5);
  EXPECT_LT((g::skew(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((g::vee(g::skew(a)) - a).norm(), 1e-15);
  const Vector3d rpy(0.1, -0.3, 2.5);
  EXPECT_LT((g::rpy_of(g::quat_from_rpy(rpy.x(), rpy.y(), rpy.z())) - rpy).norm(), 1e-12);
  EXPECT_NEAR(g::yaw_of(g::quat_from_yaw(-2.0)), -2.0, 1e-12);
  EXPECT_NEAR(g::tilt_of(g::quat_from_rpy(0.2, 0, 1.0)), 0.2, 1e-12);
  EXPECT_NEAR(g::wrap_angle(3 * g::kPi), g::kPi, 1e-12);
  EXPECT_NEAR(g::wrap_angle(-g::kPi), g::kPi, 1e-12);
}

TEST(Geometry, PoseComposeAndInverse) {
  aerie::Rng rng(5);
  const g::Pose T_AB{g::quat_exp(random_vector(rng, 1)), random_vector(rng, 3)};
  const g::Pose T_BC{g::quat_exp(random_vector(rng, 1)), random_vector(rng, 3)};
  const Vector3d x_C = random_vector(rng, 2);
  EXPECT_LT(((T_AB * T_BC) * x_C - T_AB * (T_BC * x_C)).norm(), 1e-12);
  EXPECT_LT((T_AB.inverse() * (T_AB * x_C) - x_C).norm(), 1e-12);
}

TEST(Geometry, NedFrdConversions) {
  // A vehicle pointing north (NED yaw 0) points along +y in ENU (ENU yaw +90 deg).
  const Quaterniond q_enu = g::ned_frd_to_enu_flu(Quaterniond::Identity());
  EXPECT_NEAR(g::yaw_of(q_enu), g::kPi / 2, 1e-12);
  EXPECT_NEAR(g::tilt_of(q_enu), 0.0, 1e-12);
  EXPECT_LT((g::ned_to_enu(Vector3d(1, 2, 3)) - Vector3d(2, 1, -3)).norm(), 1e-15);
  EXPECT_NEAR(g::heading_to_enu_yaw(0.0), g::kPi / 2, 1e-12);
  // A body-frame vector rotated by the converted attitude equals the converted
  // NED vector rotated by the NED attitude.
  const Quaterniond q_ned = g::quat_from_rpy(0.2, -0.1, 0.7);
  const Vector3d v_frd(0.3, -1.0, 2.0);
  const Vector3d lhs = g::ned_frd_to_enu_flu(q_ned) * g::frd_to_flu(v_frd);
  const Vector3d rhs = g::ned_to_enu(q_ned * v_frd);
  EXPECT_LT((lhs - rhs).norm(), 1e-12);
}

}  // namespace
