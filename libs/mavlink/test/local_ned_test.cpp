#include "aerie/mavlink/local_ned.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "aerie/geometry/rotation.hpp"

namespace ml = aerie::mavlink;
namespace g = aerie::geometry;
using Eigen::Vector3d;

namespace {

aerie::msgs::TrajectoryPoint a_reference() {
  aerie::msgs::TrajectoryPoint r;
  r.t = aerie::Timestamp::from_seconds(12.5);
  r.p_WB = Vector3d(3.0, -2.0, 5.0);  // 3 m east, 2 m south, 5 m up
  r.v_WB = Vector3d(1.0, 0.5, -0.25);
  r.a_WB = Vector3d(0.1, -0.2, 0.3);
  r.yaw = g::deg_to_rad(30.0);  // x_B 30 degrees north of east
  return r;
}

}  // namespace

// ENU (east, north, up) and NED (north, east, down); an ENU yaw of 30
// degrees (from east, counter-clockwise) is a heading of 60 degrees.
TEST(LocalNed, AReferenceIsTheSetpointPx4Follows) {
  const auto s = ml::setpoint_of(a_reference(), 12500, {1, 1});
  EXPECT_EQ(s.coordinate_frame, ml::kFrameLocalNed);
  EXPECT_EQ(s.type_mask, ml::typemask::kYawRate) << "position, velocity, acceleration and yaw";
  EXPECT_FLOAT_EQ(s.x, -2.0f);
  EXPECT_FLOAT_EQ(s.y, 3.0f);
  EXPECT_FLOAT_EQ(s.z, -5.0f);
  EXPECT_FLOAT_EQ(s.vx, 0.5f);
  EXPECT_FLOAT_EQ(s.vy, 1.0f);
  EXPECT_FLOAT_EQ(s.vz, 0.25f);
  EXPECT_FLOAT_EQ(s.afz, -0.3f);
  EXPECT_NEAR(s.yaw, g::deg_to_rad(60.0), 1e-6);
  EXPECT_EQ(s.target_system, 1);

  const auto back = ml::reference_of(s, a_reference().t, 0.0);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_LT((back->p_WB - a_reference().p_WB).norm(), 1e-6);
  EXPECT_LT((back->v_WB - a_reference().v_WB).norm(), 1e-6);
  EXPECT_LT((back->a_WB - a_reference().a_WB).norm(), 1e-6);
  EXPECT_NEAR(back->yaw, a_reference().yaw, 1e-6);
}

TEST(LocalNed, SetpointsItDoesNotFollowAreRefusedWithTheReason) {
  auto s = ml::setpoint_of(a_reference(), 0, {1, 1});
  auto body = s;
  body.coordinate_frame = 8;  // MAV_FRAME_BODY_NED
  EXPECT_FALSE(ml::reference_of(body, {}, 0.0).ok());
  auto velocity_only = s;
  velocity_only.type_mask = ml::typemask::kPosition | ml::typemask::kAcceleration;
  const auto r = ml::reference_of(velocity_only, {}, 0.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("position"), std::string::npos) << r.error().message;
  auto half_velocity = s;
  half_velocity.type_mask = ml::typemask::kVx;
  EXPECT_FALSE(ml::reference_of(half_velocity, {}, 0.0).ok());
  auto nan = s;
  nan.vy = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(ml::reference_of(nan, {}, 0.0).ok());
  // An ignored field may hold anything, a NaN too.
  auto no_velocity = nan;
  no_velocity.type_mask = ml::typemask::kVelocity | ml::typemask::kYawRate;
  const auto ok = ml::reference_of(no_velocity, {}, 0.0);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->v_WB, Vector3d::Zero());
  // No yaw: the current heading is held.
  auto no_yaw = s;
  no_yaw.type_mask = ml::typemask::kYaw | ml::typemask::kYawRate;
  EXPECT_DOUBLE_EQ(ml::reference_of(no_yaw, {}, 1.25).value().yaw, 1.25);
}

// The vehicle pitched nose-down 10 degrees while heading north (ENU yaw 90
// degrees): in NED/FRD the same attitude is heading 0, pitch -10 degrees.
TEST(LocalNed, TheEstimateTravelsAsLocalPositionAndAttitudeAndComesBack) {
  aerie::msgs::StateEstimate e;
  e.t = aerie::Timestamp::from_seconds(3.0);
  e.p_WB = Vector3d(1.0, 2.0, 3.0);
  e.v_WB = Vector3d(-0.5, 0.25, 1.0);
  // ENU/FLU: yaw 90 degrees about z_W, then nose down: a positive pitch about y_B (FLU's y is
  // left).
  e.q_WB = Eigen::AngleAxisd(g::kPi / 2.0, Vector3d::UnitZ()) *
           Eigen::AngleAxisd(g::deg_to_rad(10.0), Vector3d::UnitY());
  e.w_WB_B = Vector3d(0.1, -0.2, 0.3);
  e.valid = true;
  const auto lp = ml::local_position_of(e, 3000);
  const auto att = ml::attitude_of(e, 3000);
  EXPECT_FLOAT_EQ(lp.x, 2.0f);
  EXPECT_FLOAT_EQ(lp.y, 1.0f);
  EXPECT_FLOAT_EQ(lp.z, -3.0f);
  // FRD body rates: roll the same, pitch and yaw negated.
  EXPECT_FLOAT_EQ(att.rollspeed, 0.1f);
  EXPECT_FLOAT_EQ(att.pitchspeed, 0.2f);
  EXPECT_FLOAT_EQ(att.yawspeed, -0.3f);
  // Heading north and nose down in NED/FRD: the body's x axis points north and down.
  const Eigen::Quaterniond q_NED_FRD(att.q1, att.q2, att.q3, att.q4);
  const Vector3d x_B_in_NED = q_NED_FRD * Vector3d::UnitX();
  EXPECT_NEAR(x_B_in_NED.x(), std::cos(g::deg_to_rad(10.0)), 1e-6);
  EXPECT_NEAR(x_B_in_NED.y(), 0.0, 1e-6);
  EXPECT_NEAR(x_B_in_NED.z(), std::sin(g::deg_to_rad(10.0)), 1e-6) << "down is +z in NED";

  const auto back = ml::estimate_of(lp, att, e.t);
  EXPECT_TRUE(back.valid);
  EXPECT_LT((back.p_WB - e.p_WB).norm(), 1e-6);
  EXPECT_LT((back.v_WB - e.v_WB).norm(), 1e-6);
  EXPECT_LT(g::rad_to_deg(g::angle_between(back.q_WB, e.q_WB)), 1e-4);
  EXPECT_LT((back.w_WB_B - e.w_WB_B).norm(), 1e-6);

  auto broken = att;
  broken.q1 = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(ml::estimate_of(lp, broken, e.t).valid);
  auto zero = att;
  zero.q1 = zero.q2 = zero.q3 = zero.q4 = 0.0f;
  EXPECT_FALSE(ml::estimate_of(lp, zero, e.t).valid);
}

// LANDING_TARGET as PX4's precision landing takes it: local NED, position
// valid, a fiducial, the time in microseconds of the autopilot's clock.
TEST(LocalNed, ThePadIsALandingTargetInLocalNed) {
  const auto m =
      ml::landing_target_of(Vector3d(1.0, 2.0, -0.1), aerie::Timestamp::from_seconds(12.5));
  EXPECT_EQ(m.time_usec, 12'500'000u);
  EXPECT_EQ(m.frame, 1) << "MAV_FRAME_LOCAL_NED";
  EXPECT_FLOAT_EQ(m.x, 2.0f) << "north is ENU's y";
  EXPECT_FLOAT_EQ(m.y, 1.0f) << "east is ENU's x";
  EXPECT_FLOAT_EQ(m.z, 0.1f) << "down";
  EXPECT_EQ(m.position_valid, 1);
  EXPECT_EQ(m.type, 3) << "LANDING_TARGET_TYPE_VISION_FIDUCIAL";
}

// HIGHRES_IMU and ODOMETRY both ways: FLU/ENU here, FRD/NED on the link.
TEST(LocalNed, ImuAndOdometryRoundTrip) {
  aerie::msgs::ImuSample s;
  s.t = aerie::Timestamp::from_seconds(3.25);
  s.f_B = Vector3d(0.1, 0.2, 9.8);
  s.w_B = Vector3d(0.01, -0.02, 0.3);
  const auto m = ml::highres_imu_of(s);
  EXPECT_EQ(m.time_usec, 3'250'000u);
  EXPECT_FLOAT_EQ(m.zacc, -9.8f) << "at rest, FRD's z reads -g";
  EXPECT_FLOAT_EQ(m.zgyro, -0.3f);
  const auto back = ml::imu_of(m, s.t);
  ASSERT_TRUE(back);
  EXPECT_LT((back->f_B - s.f_B).norm(), 1e-5);
  EXPECT_LT((back->w_B - s.w_B).norm(), 1e-6);

  aerie::msgs::StateEstimate e;
  e.p_WB = Vector3d(4, -5, 6);
  e.v_WB = Vector3d(1, 2, -0.5);
  e.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()));
  e.w_WB_B = Vector3d(0.1, 0.2, 0.3);
  e.valid = true;
  const auto o = ml::odometry_of(e, 9'000'000);
  EXPECT_FLOAT_EQ(o.x, -5.0f) << "north";
  EXPECT_FLOAT_EQ(o.z, -6.0f) << "down";
  const auto r = ml::estimate_of(o, aerie::Timestamp::from_seconds(9.0));
  ASSERT_TRUE(r.valid);
  EXPECT_LT((r.p_WB - e.p_WB).norm(), 1e-5);
  EXPECT_LT((r.v_WB - e.v_WB).norm(), 1e-5);
  EXPECT_LT(r.q_WB.angularDistance(e.q_WB), 1e-5);
  EXPECT_LT((r.w_WB_B - e.w_WB_B).norm(), 1e-6);
}
