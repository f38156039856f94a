#include <gtest/gtest.h>

#include <cmath>

#include "aerie/control/attitude_controller.hpp"
#include "aerie/control/emergency_landing.hpp"
#include "aerie/control/flight_controller.hpp"
#include "aerie/control/translation_controller.hpp"
#include "aerie/geometry/rotation.hpp"
#include "control_test_support.hpp"

namespace {

namespace c = aerie::control;
namespace geo = aerie::geometry;
using Eigen::Quaterniond;
using Eigen::Vector3d;

TEST(TranslationController, ThrustVectorStaysInsideTheCone) {
  const auto p = c::testing::default_params();
  c::TranslationController t(p);
  aerie::msgs::StateEstimate s;
  s.valid = true;
  t.reset(s);
  aerie::msgs::TrajectoryPoint far;
  far.p_WB = Vector3d(50, -30, 0);  // a huge error in every direction
  for (int k = 0; k < 500; ++k) {
    const auto sp = t.update(far, s, 0.01);
    EXPECT_LE(geo::tilt_of_thrust(sp.thrust_W), p.tilt_max_rad + 1e-12);
  }
  EXPECT_TRUE(t.saturated());
  EXPECT_EQ(t.integral().norm(), 0.0);  // anti-windup: no integration while saturated
}

TEST(TranslationController, ConsistentTrajectoryPassesThePrefilterWithoutLag) {
  const auto p = c::testing::default_params();
  c::TranslationController t(p);
  aerie::msgs::StateEstimate s;
  t.reset(s);
  // A sinusoid with consistent derivatives, starting at the state.
  const double w = 0.8;
  double max_err = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double tt = 0.01 * k;
    aerie::msgs::TrajectoryPoint r;
    r.p_WB = Vector3d(std::sin(w * tt), 0, 0);
    r.v_WB = Vector3d(w * std::cos(w * tt), 0, 0);
    r.a_WB = Vector3d(-w * w * std::sin(w * tt), 0, 0);
    r.j_WB = Vector3d(-w * w * w * std::cos(w * tt), 0, 0);
    r.s_WB = Vector3d(w * w * w * w * std::sin(w * tt), 0, 0);
    if (k == 0) {  // start consistent
      s.v_WB = Vector3d(w, 0, 0);
      t.reset(s);
    }
    (void)t.update(r, s, 0.01);
    max_err = std::max(max_err, (t.filtered_position() - r.p_WB).norm());
  }
  EXPECT_LT(max_err, 1e-5);
}

TEST(AttitudeController, TiltConvergesBeforeYawAndRatesPointTheRightWay) {
  const auto p = c::testing::default_params();
  const c::AttitudeController a(p);
  aerie::msgs::AttitudeSetpoint sp;
  sp.thrust_W = Vector3d(0, 0, 9.81);
  sp.yaw = 0.0;
  // Rolled by +0.1 rad: the command rolls back (negative x rate).
  auto r = a.update(sp, geo::quat_from_rpy(0.1, 0, 0));
  EXPECT_NEAR(r.w_B.x(), -0.1 * p.attitude_gain, 1e-3);
  EXPECT_NEAR(r.w_B.y(), 0.0, 1e-9);
  // Yawed by +0.2 rad only: pure yaw rate at the yaw bandwidth.
  r = a.update(sp, geo::quat_from_yaw(0.2));
  EXPECT_NEAR(r.w_B.z(), -0.2 * p.yaw_gain, 2e-3);
  EXPECT_NEAR(r.w_B.head<2>().norm(), 0.0, 1e-12);
  // Collective is the thrust projected on the current body z.
  EXPECT_NEAR(a.update(sp, geo::quat_from_rpy(0.3, 0, 0)).thrust_mps2, 9.81 * std::cos(0.3), 1e-9);
  // The desired attitude has the set-point's yaw exactly.
  sp.thrust_W = Vector3d(2, -1, 9.81);
  sp.yaw = 1.2;
  EXPECT_NEAR(geo::yaw_of(c::AttitudeController::desired_attitude(sp)), 1.2, 1e-12);
}

TEST(EmergencyLanding, ThrustProfileAndTouchdown) {
  const auto p = c::testing::default_params();
  c::EmergencyLandingController e(p);
  e.engage(aerie::Timestamp{}, 9.81, 10.0, 0.3);
  const auto drop = e.update(aerie::Timestamp::from_seconds(0.1), 9.8);
  EXPECT_NEAR(drop.thrust_W.z(), 9.81 * 0.75, 1e-9);
  EXPECT_EQ(drop.thrust_W.head<2>().norm(), 0.0);  // level
  EXPECT_EQ(drop.yaw, 0.3);
  const auto hold = e.update(aerie::Timestamp::from_seconds(2.0), 9.8);
  EXPECT_LT(hold.thrust_W.z(), 9.81);
  EXPECT_GT(hold.thrust_W.z(), 9.5);
  EXPECT_FALSE(e.touched_down());
  (void)e.update(aerie::Timestamp::from_seconds(5.0), 60.0);  // impact
  EXPECT_TRUE(e.touched_down());
}

// The gyro fails (its samples stop or repeat): the rate loop must not feed
// the stale value back. It holds the torque it has needed lately -- here a
// steady trim against a constant 0.05 rad/s roll-rate error -- whatever the
// stale sample says.
TEST(FlightController, WithoutMeasuredRatesTheRateLoopHoldsItsTrimTorque) {
  const auto p = c::testing::default_params();
  c::FlightController fc(p);
  aerie::msgs::StateEstimate s;
  s.valid = true;
  fc.arm(s);
  aerie::msgs::TrajectoryPoint hover;
  fc.translation_step(hover, Vector3d::Zero(), s, 0.01);
  fc.attitude_step(aerie::Timestamp{}, Quaterniond::Identity(), 9.8);
  const Vector3d w_trim(0.05, 0.0, 0.0);
  aerie::msgs::MotorCommand trimmed;
  for (int k = 1; k <= 5000; ++k)  // 10 s at 500 Hz: the 1 s low-pass has settled
    trimmed = fc.rate_step(aerie::Timestamp::from_seconds(k * 0.002), w_trim, true);
  const auto t_stale = aerie::Timestamp::from_seconds(10.002);
  const Vector3d stale(3.0, -2.0, 1.0);
  const aerie::msgs::MotorCommand held = fc.rate_step(t_stale, stale, false);
  for (size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(held.rotor_speed_radps[i], trimmed.rotor_speed_radps[i], 0.05) << "rotor " << i;
  // Fed back, the same stale sample would command a very different torque.
  const aerie::msgs::MotorCommand fed = fc.rate_step(t_stale, stale, true);
  double diff = 0.0;
  for (size_t i = 0; i < 4; ++i)
    diff = std::max(diff, std::abs(fed.rotor_speed_radps[i] - trimmed.rotor_speed_radps[i]));
  EXPECT_GT(diff, 20.0);
}

}  // namespace
