// Result and Status: reading the wrong side is a bug caught in every build.

#include "aerie/core/result.hpp"

#include <gtest/gtest.h>

#include "aerie/core/check.hpp"

namespace {

using aerie::Error;
using aerie::InvariantViolation;
using aerie::Result;
using aerie::Status;

TEST(Result, HoldsAValueOrAnError) {
  const Result<int> good(3);
  ASSERT_TRUE(good);
  EXPECT_EQ(*good, 3);
  const Result<int> bad(Error{"x.yaml:2: a: expected a number"});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "x.yaml:2: a: expected a number");
}

// Checked in Release too (AERIE_CHECK), not only under assert.
TEST(Result, ReadingTheWrongSideThrowsInEveryBuild) {
  const Result<int> good(3);
  const Result<int> bad(Error{"no"});
  EXPECT_THROW((void)bad.value(), InvariantViolation);
  EXPECT_THROW((void)*bad, InvariantViolation);
  EXPECT_THROW((void)good.error(), InvariantViolation);
  EXPECT_THROW((void)Status().error(), InvariantViolation);
  EXPECT_EQ(Status(Error{"no"}).error().message, "no");
}

}  // namespace
