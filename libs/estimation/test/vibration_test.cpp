#include "aerie/estimation/vibration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/core/random.hpp"

namespace {

using aerie::estimation::VibrationMonitor;
using aerie::estimation::VibrationParams;
using Eigen::Vector3d;

constexpr double kDt = 0.005;  // 200 Hz

Vector3d draw(aerie::Rng& rng, double sigma) {
  return sigma * Vector3d(rng.normal(), rng.normal(), rng.normal());
}

// White noise of density d at 200 Hz has a per-sample sigma of d sqrt(200):
// the monitor gives d back, for the accelerometer and the gyro apart.
TEST(Vibration, MeasuresTheDensityOfWhiteNoise) {
  VibrationMonitor m{VibrationParams{}};
  aerie::Rng rng{3};
  const double d_a = 0.07, d_w = 1.4e-3;
  for (int i = 0; i < 2000; ++i) {
    m.add(Vector3d(0, 0, 9.81) + draw(rng, d_a / std::sqrt(kDt)), draw(rng, d_w / std::sqrt(kDt)),
          kDt);
  }
  EXPECT_NEAR(m.accel_density(), d_a, 0.1 * d_a);
  EXPECT_NEAR(m.gyro_density(), d_w, 0.1 * d_w);
}

// The vehicle's own motion, slow against the IMU's rate, is not vibration:
// a 2 m/s^2, 1 Hz manoeuvre over datasheet noise reads as the datasheet's.
TEST(Vibration, TheVehiclesOwnMotionIsNotVibration) {
  VibrationMonitor m{VibrationParams{}};
  aerie::Rng rng{4};
  const double d_a = 4e-3;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * kDt;
    const Vector3d motion(2.0 * std::sin(2 * M_PI * t), 0, 9.81);
    m.add(motion + draw(rng, d_a / std::sqrt(kDt)), Vector3d::Zero(), kDt);
  }
  EXPECT_LT(m.accel_density(), 1.5 * d_a);
  EXPECT_EQ(m.choose(d_a, m.accel_density()), d_a);
}

// A touchdown's impact or a bias step is one large difference: it moves
// the measured density by little, where without the clip it read 15 times
// the datasheet's for seconds. Vibration that stays builds up within 1 s.
TEST(Vibration, AShockIsNotVibrationButVibrationThatStaysIs) {
  VibrationMonitor m{VibrationParams{}};
  aerie::Rng rng{6};
  const double d_a = 4e-3, sigma = d_a / std::sqrt(kDt);
  for (int i = 0; i < 400; ++i) m.add(Vector3d(0, 0, 9.81) + draw(rng, sigma), Vector3d::Zero(), kDt);
  m.add(Vector3d(0, 0, 9.81 + 20.0), Vector3d(0, 0, 1.0), kDt);  // the impact
  for (int i = 0; i < 20; ++i) {
    m.add(Vector3d(0, 0, 9.81) + draw(rng, sigma), Vector3d::Zero(), kDt);
    EXPECT_LT(m.accel_density(), 2.0 * d_a) << i;
  }
  for (int i = 0; i < 200; ++i) m.add(Vector3d(0, 0, 9.81) + draw(rng, 1.0), Vector3d::Zero(), kDt);
  EXPECT_GT(m.accel_density(), 0.5 * 1.0 * std::sqrt(kDt)) << "1 m/s^2 rms after 1 s";
}

TEST(Vibration, NothingIsClaimedBeforeTheTimeConstantNorFromBadSamples) {
  VibrationMonitor m{VibrationParams{}};
  aerie::Rng rng{5};
  for (int i = 0; i < 100; ++i) m.add(draw(rng, 1.0), draw(rng, 0.1), kDt);  // 0.5 s of 1.0 s
  EXPECT_EQ(m.accel_density(), 0.0);
  m.add(Vector3d(NAN, 0, 0), Vector3d::Zero(), kDt);
  m.add(Vector3d::Zero(), Vector3d::Zero(), -kDt);
  for (int i = 0; i < 200; ++i) m.add(draw(rng, 1.0), draw(rng, 0.1), kDt);
  EXPECT_TRUE(std::isfinite(m.accel_density()));
  EXPECT_GT(m.accel_density(), 0.05);
  EXPECT_EQ(m.choose(4e-3, m.accel_density()), m.accel_density());
  m.reset();
  EXPECT_EQ(m.accel_density(), 0.0);
}

}  // namespace
