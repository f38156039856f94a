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

#include "aerie/core/duration_text.hpp"

namespace {

TEST(DurationText, ParsesUnitsAndRejectsGarbage) {
  EXPECT_EQ(aerie::parse_duration("4h").value().ns(), 4LL * 3600 * 1'000'000'000);
  EXPECT_EQ(aerie::parse_duration("90m").value().seconds(), 5400.0);
  EXPECT_EQ(aerie::parse_duration("1.5s").value().ns(), 1'500'000'000);
  EXPECT_EQ(aerie::parse_duration("250ms").value().ns(), 250'000'000);
  EXPECT_EQ(aerie::parse_duration("12").value().seconds(), 12.0);
  EXPECT_FALSE(aerie::parse_duration("4 hours").ok());
  EXPECT_FALSE(aerie::parse_duration("-3s").ok());
  EXPECT_FALSE(aerie::parse_duration("").ok());
  EXPECT_EQ(aerie::parse_duration("x").error().message,
            "'x' is not a duration (expected e.g. 90s, 15m, 4h or 250ms)");
  EXPECT_EQ(aerie::format_duration(aerie::Duration::seconds(3723.5)), "1h 02m 03.5s");
}

// 2 600 000 h overflowed int64 nanoseconds into "0.0 s simulated": a
// duration is at most ten years where it is read, and the conversion
// itself refuses what it cannot hold, in every build.
TEST(DurationText, TooLongADurationIsRefusedNotWrapped) {
  EXPECT_EQ(aerie::parse_duration("2600000h").error().message,
            "'2600000h' is longer than the longest run (10 years, 3652d)");
  EXPECT_TRUE(aerie::parse_duration("3652d").ok());
  EXPECT_THROW((void)aerie::Duration::seconds(1e10), aerie::InvariantViolation);
  EXPECT_THROW((void)aerie::Duration::seconds(NAN), aerie::InvariantViolation);
  EXPECT_THROW((void)aerie::Timestamp::from_seconds(-1e300), aerie::InvariantViolation);
}

}  // namespace
