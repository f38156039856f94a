#include "aerie/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  aerie::Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    differs |= x != c.next_u64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, DerivedStreamsIgnoreDrawHistory) {
  aerie::Rng a(7), b(7);
  for (int i = 0; i < 10; ++i) (void)b.uniform();
  aerie::Rng da = a.derive("imu"), db = b.derive("imu"), dg = a.derive("gps");
  EXPECT_EQ(da.next_u64(), db.next_u64());
  EXPECT_NE(a.derive("imu").next_u64(), dg.next_u64());
}

TEST(Rng, UniformAndNormalMoments) {
  aerie::Rng r(1);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
    sn4 += z * z * z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
  EXPECT_NEAR(sn4 / n, 3.0, 0.06);  // Gaussian kurtosis
}

}  // namespace
