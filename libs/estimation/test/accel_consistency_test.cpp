// The accelerometer consistency test as scripted time-stepped scenarios.

#include "aerie/estimation/accel_consistency.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using aerie::Duration;
using aerie::Timestamp;
using aerie::estimation::AccelConsistency;
using aerie::estimation::AccelConsistencyParams;
using aerie::estimation::HeightSource;

Timestamp at(double s) {
  return Timestamp{} + Duration::seconds(s);
}

// Baro at 50 Hz and GPS at 10 Hz, each with white N(0,1) ratios plus an
// offset, for `seconds`; returns whether the test tripped at any point.
bool fly(AccelConsistency& c, double seconds, double baro_offset, double gps_offset,
         uint32_t seed, double start = 0.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  bool tripped = false;
  for (int i = 0; i < static_cast<int>(seconds * 50); ++i) {
    const double t = start + i * 0.02;
    c.add(HeightSource::kBaro, at(t), baro_offset + n(rng));
    if (i % 5 == 0) c.add(HeightSource::kGps, at(t), gps_offset + n(rng));
    tripped = tripped || c.inconsistent(at(t));
  }
  return tripped;
}

TEST(AccelConsistency, ConsistentInnovationsNeverTripIt) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    AccelConsistency c{AccelConsistencyParams{}};
    EXPECT_FALSE(fly(c, 600.0, 0.0, 0.0, seed)) << "seed " << seed;
  }
}

TEST(AccelConsistency, TwoSourcesAgreeingAgainstTheFilterTripItForTheProbation) {
  AccelConsistencyParams p;
  AccelConsistency c{p};
  ASSERT_FALSE(fly(c, 10.0, 0.0, 0.0, 3));
  EXPECT_TRUE(fly(c, 3.0, -2.5, -2.5, 4, 10.0));
  // Back to consistent: still inflated within the probation, not after it.
  fly(c, 1.0, 0.0, 0.0, 5, 13.0);
  EXPECT_TRUE(c.inconsistent(at(14.0)));
  fly(c, 12.0, 0.0, 0.0, 6, 14.0);
  EXPECT_FALSE(c.inconsistent(at(26.0)));
}

TEST(AccelConsistency, OneSourceAloneDoesNotTripIt) {
  // A drifting barometer, or a GPS jump: the other source disagrees with it.
  AccelConsistency baro_only{AccelConsistencyParams{}};
  EXPECT_FALSE(fly(baro_only, 30.0, 4.0, 0.0, 7));
  AccelConsistency gps_only{AccelConsistencyParams{}};
  EXPECT_FALSE(fly(gps_only, 30.0, 0.0, -4.0, 8));
  // Opposite signs are no agreement either.
  AccelConsistency opposite{AccelConsistencyParams{}};
  EXPECT_FALSE(fly(opposite, 30.0, 3.0, -3.0, 9));
}

TEST(AccelConsistency, ASourceThatFellSilentNoLongerCounts) {
  AccelConsistency c{AccelConsistencyParams{}};
  // The landmark disagreed, then went out of view 5 s ago.
  for (int i = 0; i < 100; ++i) c.add(HeightSource::kLandmark, at(i * 0.05), -3.0);
  EXPECT_FALSE(c.inconsistent(at(5.0)));
  std::mt19937 rng(10);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) c.add(HeightSource::kBaro, at(10.0 + i * 0.02), -3.0 + n(rng));
  EXPECT_FALSE(c.inconsistent(at(14.0)));
  EXPECT_LT(c.mean_ratio(HeightSource::kBaro), -2.0);
}

TEST(AccelConsistency, NonFiniteRatiosAreIgnored) {
  AccelConsistency c{AccelConsistencyParams{}};
  c.add(HeightSource::kBaro, at(0.0), 0.0);
  c.add(HeightSource::kBaro, at(1.0), std::nan(""));
  c.add(HeightSource::kBaro, at(2.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(c.mean_ratio(HeightSource::kBaro), 0.0);
}

}  // namespace
