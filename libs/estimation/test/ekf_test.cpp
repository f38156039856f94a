#include "aerie/estimation/ekf.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "aerie/geometry/rotation.hpp"

namespace e = aerie::estimation;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

e::Ekf at_rest() {
  e::Ekf f(9.81, e::ProcessNoise{});
  e::NavState x;
  x.p_WB = Vector3d(1, 2, 3);
  f.reset(x, e::Covariance::Identity() * 0.01);
  return f;
}

TEST(Ekf, PropagationAtRestKeepsTheStateAndGrowsTheCovariance) {
  e::Ekf f = at_rest();
  const double p0 = f.covariance()(e::idx::kV, e::idx::kV);
  for (int k = 0; k < 200; ++k) f.propagate(Vector3d::Zero(), Vector3d(0, 0, 9.81), 0.005);
  EXPECT_LT((f.state().p_WB - Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT(f.state().v_WB.norm(), 1e-12);
  EXPECT_GT(f.covariance()(e::idx::kV, e::idx::kV), p0);
  EXPECT_LT((f.covariance() - f.covariance().transpose()).norm(), 1e-12);
}

TEST(Ekf, PositionUpdateMovesTowardsTheMeasurementAndShrinksUncertainty) {
  e::Ekf f = at_rest();
  const double before = f.covariance()(0, 0);
  const auto r =
      f.update_gps_position(Vector3d(1.1, 2, 3), Eigen::Matrix3d::Identity() * 0.01, 16.0);
  EXPECT_TRUE(r.accepted);
  EXPECT_GT(f.state().p_WB.x(), 1.0);
  EXPECT_LT(f.covariance()(0, 0), before);
}

TEST(Ekf, GateRejectsAnOutlierWithoutTouchingTheState) {
  e::Ekf f = at_rest();
  const auto r =
      f.update_gps_position(Vector3d(50, 2, 3), Eigen::Matrix3d::Identity() * 0.01, 16.0);
  EXPECT_FALSE(r.accepted);
  EXPECT_GT(r.nis, 16.0);
  EXPECT_EQ(f.state().p_WB, Vector3d(1, 2, 3));
}

// --- Each measurement model against its definition -----------------------
//
// The test writes each sensor's measurement equation down from its
// definition (ekf.hpp), differentiates it numerically over the error state
// (composed as the filter composes it: additive, rotations on the right),
// and checks that the filter's update is the Kalman update of that model:
// its NIS is r^T S^-1 r with S = H P H^T + R, and the innovation left after
// it is R S^-1 r. A wrong Jacobian -- a sign, a lever arm, a frame -- fails
// both.

using Model = std::function<VectorXd(const e::NavState&)>;

e::NavState boxplus(e::NavState x, const Eigen::Matrix<double, e::kStateDim, 1>& dx) {
  namespace i = e::idx;
  x.p_WB += dx.segment<3>(i::kP);
  x.v_WB += dx.segment<3>(i::kV);
  x.q_WB = (x.q_WB * aerie::geometry::quat_exp(dx.segment<3>(i::kTheta))).normalized();
  x.b_w += dx.segment<3>(i::kBg);
  x.b_a += dx.segment<3>(i::kBa);
  x.p_BG += dx.segment<3>(i::kPbg);
  x.q_BM = (x.q_BM * aerie::geometry::quat_exp(dx.segment<3>(i::kThetaBm))).normalized();
  x.m_W = (x.m_W + dx.segment<3>(i::kMw)).normalized();
  x.b_p += dx[i::kBp];
  x.p_BP += dx.segment<3>(i::kPbp);
  x.b_G += dx.segment<3>(i::kBgps);
  return x;
}

Eigen::MatrixXd numerical_jacobian(const Model& h, const e::NavState& x) {
  const int m = static_cast<int>(h(x).size());
  Eigen::MatrixXd H(m, e::kStateDim);
  constexpr double kStep = 1e-6;
  for (int k = 0; k < e::kStateDim; ++k) {
    Eigen::Matrix<double, e::kStateDim, 1> d = Eigen::Matrix<double, e::kStateDim, 1>::Zero();
    d[k] = kStep;
    H.col(k) = (h(boxplus(x, d)) - h(boxplus(x, -d))) / (2 * kStep);
  }
  return H;
}

// A vehicle rolled, pitched and yawed, with every extra state away from zero.
e::NavState general_state() {
  e::NavState x;
  x.p_WB = Vector3d(3.0, -2.0, 5.0);
  x.v_WB = Vector3d(1.0, 0.5, -0.2);
  x.q_WB = aerie::geometry::quat_from_rpy(0.2, -0.15, 1.1);
  x.p_BG = Vector3d(0.05, -0.02, 0.15);
  x.q_BM = aerie::geometry::quat_from_rpy(0.03, 0.02, -0.05);
  x.m_W = Vector3d(0.1, 0.45, -0.85).normalized();
  x.b_p = 0.4;
  x.p_BP = Vector3d(-0.03, 0.04, 0.02);
  x.b_G = Vector3d(0.3, -0.2, 0.5);
  return x;
}

// Covariance p on every error state (but the field's, whose normalisation
// takes out the radial part of an update), to excite every Jacobian block.
e::Covariance prior(double p) {
  e::Covariance P = e::Covariance::Identity() * p;
  P.block<3, 3>(e::idx::kMw, e::idx::kMw).setZero();
  return P;
}

// Updates a filter at `x` with the measurement h(x) + r through `update`
// and checks it against the model's numerical Jacobian.
template <class Update>
void check_update(const Model& h, const VectorXd& r, const Eigen::MatrixXd& R, Update update) {
  const e::NavState x = general_state();
  const double p = 1e-4;
  e::Ekf f(9.81, e::ProcessNoise{});
  f.reset(x, prior(p));
  const VectorXd z = h(x) + r;
  const e::UpdateResult res = update(f, z);
  ASSERT_TRUE(res.accepted);
  const Eigen::MatrixXd H = numerical_jacobian(h, x);
  const Eigen::MatrixXd P = prior(p);
  const Eigen::MatrixXd S = H * P * H.transpose() + R;
  const double nis = r.dot(S.ldlt().solve(r));
  EXPECT_NEAR(res.nis, nis, 1e-5 * nis) << "the innovation covariance is not the model's";
  const VectorXd left = z - h(f.state());
  const VectorXd expected = R * S.ldlt().solve(r);
  EXPECT_LT((left - expected).norm(), 1e-3 * r.norm())
      << "left " << left.transpose() << ", expected " << expected.transpose();
}

TEST(EkfModels, GpsPositionIsTheAntennaWithItsLeverArmAndTheReceiversError) {
  const Model h = [](const e::NavState& x) -> VectorXd { return x.p_WB + x.q_WB * x.p_BG + x.b_G; };
  const Matrix3d R = Matrix3d::Identity() * 4e-4;
  check_update(h, Vector3d(0.01, -0.02, 0.015), R,
               [&](e::Ekf& f, const VectorXd& z) { return f.update_gps_position(z, R, 1e9); });
}

TEST(EkfModels, GpsVelocityIsTheAntennasWithTheRotationsLeverArm) {
  const Vector3d w_B(0.3, -0.2, 0.5);
  const Model h = [&](const e::NavState& x) -> VectorXd {
    return x.v_WB + x.q_WB * w_B.cross(x.p_BG);
  };
  const Matrix3d R = Matrix3d::Identity() * 1e-4;
  check_update(h, Vector3d(0.01, 0.005, -0.01), R,
               [&](e::Ekf& f, const VectorXd& z) { return f.update_gps_velocity(z, R, w_B, 1e9); });
}

TEST(EkfModels, GpsVelocityAxesFuseOnlyTheirComponents) {
  const e::NavState x = general_state();
  const Vector3d w_B = Vector3d::Zero();
  for (const auto axes : {e::VelocityAxes::kHorizontal, e::VelocityAxes::kVertical}) {
    e::Ekf f(9.81, e::ProcessNoise{});
    f.reset(x, prior(1e-4));
    // The velocity off in the axes not fused, only: nothing to correct.
    const bool horizontal = axes == e::VelocityAxes::kHorizontal;
    const Vector3d off = horizontal ? Vector3d(0, 0, 0.5) : Vector3d(0.5, -0.5, 0);
    const e::UpdateResult res =
        f.update_gps_velocity(x.v_WB + off, Matrix3d::Identity() * 1e-4, w_B, 1e9, axes);
    ASSERT_TRUE(res.accepted);
    EXPECT_NEAR(res.nis, 0.0, 1e-12);
    EXPECT_LT((f.state().v_WB - x.v_WB).norm(), 1e-12);
  }
}

TEST(EkfModels, BaroIsTheHeightOfItsPortWithItsBias) {
  const Model h = [](const e::NavState& x) -> VectorXd {
    return Eigen::Matrix<double, 1, 1>(x.p_WB.z() + (x.q_WB * x.p_BP).z() + x.b_p);
  };
  const Eigen::Matrix<double, 1, 1> R(0.09);
  check_update(h, Eigen::Matrix<double, 1, 1>(0.2), R,
               [&](e::Ekf& f, const VectorXd& z) { return f.update_baro(z[0], R(0, 0), 1e9); });
}

TEST(EkfModels, MagnetometerIsTheFieldInTheSensorsFrame) {
  const Model h = [](const e::NavState& x) -> VectorXd {
    return x.q_BM.conjugate() * (x.q_WB.conjugate() * x.m_W);
  };
  const double var = 4e-4;
  check_update(h, Vector3d(0.01, -0.01, 0.005), Matrix3d::Identity() * var,
               [&](e::Ekf& f, const VectorXd& z) { return f.update_mag(z, var, 1e9); });
}

TEST(EkfModels, ALandmarkFixIsThePositionOfB) {
  const Model h = [](const e::NavState& x) -> VectorXd { return x.p_WB; };
  const Matrix3d R = Matrix3d::Identity() * 1e-4;
  check_update(h, Vector3d(0.02, 0.01, -0.01), R,
               [&](e::Ekf& f, const VectorXd& z) { return f.update_position(z, R, 1e9); });
}

// A heading error seen by the magnetometer is corrected in the right sense.
// (Only the rotation across the field is observable: with a horizontal field
// all of a yaw error is.)
TEST(EkfModels, TheMagnetometerTurnsAWrongHeadingBack) {
  e::NavState truth = general_state();
  truth.m_W = Vector3d::UnitY();
  e::NavState x = truth;
  x.q_WB = aerie::geometry::quat_from_yaw(0.1) * truth.q_WB;  // yawed 0.1 rad too far
  e::Ekf f(9.81, e::ProcessNoise{});
  e::Covariance P = e::Covariance::Identity() * 1e-8;
  P.block<3, 3>(e::idx::kTheta, e::idx::kTheta) = Matrix3d::Identity() * 0.05;
  f.reset(x, P);
  const Vector3d m_M = truth.q_BM.conjugate() * (truth.q_WB.conjugate() * truth.m_W);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(f.update_mag(m_M, 1e-4, 1e9).accepted);
  const double before = aerie::geometry::angle_between(x.q_WB, truth.q_WB);
  const double after = aerie::geometry::angle_between(f.state().q_WB, truth.q_WB);
  EXPECT_LT(after, 0.1 * before);
}

}  // namespace
