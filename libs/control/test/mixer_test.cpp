#include "aerie/control/mixer.hpp"

#include <gtest/gtest.h>

#include "control_test_support.hpp"

namespace {

using aerie::control::Mixer;
using Eigen::Vector3d;

const double kHoverN = 1.65 * 9.80665;

TEST(Mixer, ExactWhenNothingSaturates) {
  const auto p = aerie::control::testing::default_params();
  const Mixer m(p);
  const Vector3d tau(0.05, -0.03, 0.01);
  const auto r = m.mix(kHoverN, tau);
  EXPECT_FALSE(r.saturated);
  EXPECT_NEAR(r.collective_n, kHoverN, 1e-9);
  EXPECT_LT((r.torque_nm - tau).norm(), 1e-12);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.rotor_thrust(r.rotor_speed_radps[i]), r.thrust_n[i], 1e-9);  // motor map inverse
  }
}

TEST(Mixer, UnderSaturationRollPitchArePreservedBeforeCollectiveAndYaw) {
  const auto p = aerie::control::testing::default_params();
  const Mixer m(p);
  const double t_max = m.max_thrust_n(), t_min = m.min_thrust_n();
  // High collective + roll + pitch + yaw: something must give.
  {
    const Vector3d tau(0.6, 0.4, 0.2);
    const auto r = m.mix(4.0 * t_max - 1.0, tau);
    EXPECT_TRUE(r.saturated);
    EXPECT_NEAR(r.torque_nm.x(), tau.x(), 1e-9);              // roll kept
    EXPECT_NEAR(r.torque_nm.y(), tau.y(), 1e-9);              // pitch kept
    EXPECT_LT(r.collective_n, 4.0 * t_max - 1.0);             // collective gave way
    EXPECT_LT(std::abs(r.torque_nm.z()), std::abs(tau.z()));  // and yaw
    for (double t : r.thrust_n) {
      EXPECT_LE(t, t_max + 1e-9);
      EXPECT_GE(t, t_min - 1e-9);
    }
  }
  // Feasible roll/pitch/collective but too much yaw: only yaw is reduced.
  {
    const Vector3d tau(0.3, -0.2, 0.5);
    const auto r = m.mix(kHoverN, tau);
    EXPECT_TRUE(r.saturated);
    EXPECT_NEAR(r.torque_nm.x(), tau.x(), 1e-9);
    EXPECT_NEAR(r.torque_nm.y(), tau.y(), 1e-9);
    EXPECT_NEAR(r.collective_n, kHoverN, 1e-9);
    EXPECT_GT(r.torque_nm.z(), 0.0);
    EXPECT_LT(r.torque_nm.z(), tau.z());
  }
  // Low collective with roll: the collective is raised to keep the roll torque.
  {
    const Vector3d tau(0.4, 0.0, 0.0);
    const auto r = m.mix(4.0 * t_min + 0.1, tau);
    EXPECT_NEAR(r.torque_nm.x(), 0.4, 1e-9);
    EXPECT_GT(r.collective_n, 4.0 * t_min + 0.1);
  }
  // Roll/pitch beyond what the rotors can give at all: scaled, never exceeded.
  {
    const Vector3d tau(5.0, 0.0, 0.0);
    const auto r = m.mix(kHoverN, tau);
    EXPECT_GT(r.torque_nm.x(), 0.0);
    EXPECT_LE(r.torque_nm.x(), 5.0);
    EXPECT_NEAR(r.torque_nm.x(), 0.21 * (t_max - t_min), 1e-9);
  }
}

}  // namespace
