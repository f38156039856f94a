#include "aerie/guidance/flatness.hpp"

#include <gtest/gtest.h>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/transfer.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
namespace geo = aerie::geometry;
using aerie::msgs::TrajectoryPoint;
using Eigen::Vector3d;

namespace {

// An aggressive transfer with a large yaw change and tilt, plus the example mission.
std::vector<g::Trajectory> trajectories() {
  TrajectoryPoint a, b;
  a.p_WB = Vector3d(0, 0, 5);
  a.yaw = -2.5;
  b.p_WB = Vector3d(6, 4, 7);
  b.v_WB = Vector3d(1, -1, 0.5);
  b.yaw = 2.0;
  b.yaw_rate = 0.5;
  auto mission = g::build_mission_trajectory(g::testing::field_survey(),
                                             g::testing::pelican_limits(), g::testing::planner());
  return {g::make_transfer(a, b, 3.0), std::move(mission).value()};
}

TEST(Flatness, AgreesWithNumericalDifferentiationOfTheSampledTrajectory) {
  const double gravity = geo::kGravity;
  for (const auto& traj : trajectories()) {
    const double h = 1e-4;
    double max_rate_err = 0.0, max_peak_rate = 0.0;
    for (double t = 2 * h; t < traj.duration() - 2 * h; t += traj.duration() / 97.0) {
      const TrajectoryPoint ref = traj.sample(t);
      const g::FlatState s = g::flat_state(ref, gravity);
      // Thrust direction and magnitude match the acceleration.
      const Vector3d thrust = ref.a_WB + Vector3d(0, 0, gravity);
      EXPECT_NEAR(s.thrust_mps2, thrust.norm(), 1e-12);
      EXPECT_LT((s.q_WB * Vector3d::UnitZ() - thrust.normalized()).norm(), 1e-12);
      // Heading: body x projected on the horizontal plane points along yaw.
      EXPECT_NEAR(geo::wrap_angle(geo::yaw_of(s.q_WB) - ref.yaw), 0.0, 1e-9);
      // Body rates against the central difference of the attitude.
      const g::FlatState lo = g::flat_state(traj.sample(t - h), gravity);
      const g::FlatState hi = g::flat_state(traj.sample(t + h), gravity);
      const Vector3d w_num = geo::quat_log(lo.q_WB.conjugate() * hi.q_WB) / (2 * h);
      max_rate_err = std::max(max_rate_err, (w_num - s.w_WB_B).norm());
      max_peak_rate = std::max(max_peak_rate, s.w_WB_B.norm());
    }
    EXPECT_LT(max_rate_err, 1e-6);
    EXPECT_GT(max_peak_rate, 0.05);  // the test exercises real rotation
  }
}

TEST(Flatness, HoverIsLevelWithHoverThrust) {
  TrajectoryPoint hover;
  hover.yaw = 1.0;
  const g::FlatState s = g::flat_state(hover, 9.81);
  EXPECT_NEAR(s.thrust_mps2, 9.81, 1e-12);
  EXPECT_NEAR(geo::tilt_of(s.q_WB), 0.0, 1e-12);
  EXPECT_NEAR(geo::yaw_of(s.q_WB), 1.0, 1e-12);
  EXPECT_LT(s.w_WB_B.norm(), 1e-12);
}

}  // namespace
