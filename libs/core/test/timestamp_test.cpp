#include "aerie/core/timestamp.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Timestamp, ExactIntegerArithmetic) {
  using aerie::Duration;
  using aerie::Timestamp;
  const Duration dt = Duration::period_of(1000.0);
  EXPECT_EQ(dt.ns(), 1'000'000);
  Timestamp t;
  for (int i = 0; i < 3'600'000; ++i) t += dt;  // one hour at 1 kHz
  EXPECT_EQ(t.ns(), 3'600'000'000'000LL);
  EXPECT_DOUBLE_EQ(t.seconds(), 3600.0);
  EXPECT_EQ((t - Timestamp::from_seconds(1.5)).ns(), 3'598'500'000'000LL);
  EXPECT_LT(Timestamp::from_ns(1), Timestamp::from_ns(2));
  EXPECT_EQ(Duration::seconds(0.05).ns(), 50'000'000);
}

}  // namespace
