#include <gtest/gtest.h>

#include "aerie/core/random.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/vision/bundle_calibration.hpp"

namespace v = aerie::vision;
using Eigen::Vector3d;

namespace {

TEST(CalibrationMath, GeometricMedianIgnoresOutliers) {
  aerie::Rng rng(2);
  std::vector<Vector3d> pts;
  for (int i = 0; i < 300; ++i)
    pts.emplace_back(rng.normal(1, 0.01), rng.normal(2, 0.01), rng.normal(0, 0.01));
  for (int i = 0; i < 30; ++i) pts.emplace_back(10, -5, 3);  // 10 % gross outliers
  const Vector3d m = v::geometric_median(pts);
  EXPECT_LT((m - Vector3d(1, 2, 0)).norm(), 0.005);
  Vector3d mean = Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  EXPECT_GT((mean / 330.0 - Vector3d(1, 2, 0)).norm(), 0.5);  // the mean would be dragged off
}

TEST(CalibrationMath, MarkleyMeanIsSignInvariantAndExact) {
  aerie::Rng rng(4);
  const Eigen::Quaterniond truth = aerie::geometry::quat_from_rpy(0.1, -0.2, 1.3);
  std::vector<Eigen::Quaterniond> qs;
  for (int i = 0; i < 500; ++i) {
    Eigen::Quaterniond q =
        truth * aerie::geometry::quat_exp(
                    Vector3d(rng.normal(0, 0.02), rng.normal(0, 0.02), rng.normal(0, 0.02)));
    if (i % 2 == 0) q.coeffs() = -q.coeffs();  // the same rotation, other sign
    qs.push_back(q);
  }
  EXPECT_LT(aerie::geometry::angle_between(v::mean_quaternion(qs), truth), 0.003);
}

}  // namespace
