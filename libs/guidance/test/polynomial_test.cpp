#include "aerie/guidance/polynomial.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aerie/core/check.hpp"
#include "aerie/core/random.hpp"
#include "aerie/guidance/trajectory.hpp"

using aerie::guidance::Derivatives;
using aerie::guidance::Polynomial9;

namespace {

double tol(double v) {
  return 1e-9 * std::max(1.0, std::abs(v));
}

TEST(Polynomial9, MeetsEveryEndConstraintTo1e9) {
  aerie::Rng rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    Derivatives a{}, b{};
    for (int r = 0; r < 5; ++r) {
      a[r] = rng.normal(0.0, 5.0);
      b[r] = rng.normal(0.0, 5.0);
    }
    const double T = rng.uniform(0.2, 30.0);
    const Polynomial9 p = Polynomial9::fully_constrained(a, b, T);
    const Derivatives at0 = p.evaluate(0.0), atT = p.evaluate(T);
    for (int r = 0; r < 5; ++r) {
      ASSERT_NEAR(at0[r], a[r], tol(a[r])) << "start derivative " << r << " T=" << T;
      ASSERT_NEAR(atT[r], b[r], tol(b[r])) << "end derivative " << r << " T=" << T;
    }
    EXPECT_NEAR(p.value(0.3 * T), p.evaluate(0.3 * T)[0], 1e-9 * std::max(1.0, p.value(0.3 * T)));
  }
}

TEST(Polynomial9, DerivativesAreConsistentWithFiniteDifferences) {
  const Polynomial9 p = Polynomial9::fully_constrained({0, 1, 0, 0, 0}, {10, -1, 0.5, 0, 0}, 4.0);
  const double h = 1e-4;
  for (double t : {0.5, 1.7, 3.2}) {
    const Derivatives lo = p.evaluate(t - h), hi = p.evaluate(t + h), mid = p.evaluate(t);
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR((hi[r] - lo[r]) / (2 * h), mid[r + 1],
                  1e-5 * std::max(1.0, std::abs(mid[r + 1])));
    }
  }
}

TEST(Polynomial9, LinearIsConstantVelocity) {
  const Polynomial9 p = Polynomial9::linear(2.0, -0.5, 8.0);
  const Derivatives d = p.evaluate(3.0);
  EXPECT_DOUBLE_EQ(d[0], 0.5);
  EXPECT_DOUBLE_EQ(d[1], -0.5);
  EXPECT_EQ(d[2], 0.0);
  EXPECT_EQ(d[4], 0.0);
}

// A zero duration divides by zero into NaN coefficients: refused in every
// build; and so is sampling a trajectory with no piece.
TEST(Polynomial9, AZeroDurationAndAnEmptyTrajectoryAreRefusedInEveryBuild) {
  EXPECT_THROW((void)Polynomial9::linear(0.0, 1.0, 0.0), aerie::InvariantViolation);
  EXPECT_THROW((void)Polynomial9::fully_constrained(Derivatives{}, Derivatives{}, -1.0),
               aerie::InvariantViolation);
  EXPECT_THROW((void)aerie::guidance::Trajectory{}.sample(0.0), aerie::InvariantViolation);
}

}  // namespace
