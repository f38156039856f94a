#include "aerie/estimation/ekf.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "aerie/geometry/rotation.hpp"

namespace aerie::estimation {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using geometry::skew;
using namespace idx;

namespace {
// The rows of a position measurement: W's x, y and z.
constexpr std::array<int, 3> kXyz{0, 1, 2};
}  // namespace

Ekf::Ekf(double gravity_mps2, const ProcessNoise& noise) : g_(gravity_mps2), q_(noise) {}

void Ekf::reset(const NavState& x, const Covariance& P) {
  x_ = x;
  P_ = P;
}

void Ekf::propagate(const Vector3d& w_m, const Vector3d& f_m, double dt) {
  if (dt <= 0.0) return;
  const Matrix3d R = x_.q_WB.toRotationMatrix();
  const Vector3d w = w_m - x_.b_w;
  const Vector3d f = f_m - x_.b_a;
  const Vector3d a = R * f - Vector3d(0, 0, g_);

  // Nominal state.
  x_.p_WB += x_.v_WB * dt + 0.5 * a * dt * dt;
  x_.v_WB += a * dt;
  x_.q_WB = (x_.q_WB * geometry::quat_exp(w * dt)).normalized();
  x_.t += Duration::seconds(dt);

  // Error state: Phi = I + F dt with the only non-identity blocks
  //   dp/dv = I dt, dv/dtheta = -R[f]x dt, dv/dba = -R dt,
  //   dtheta/dtheta = I - [w]x dt, dtheta/dbg = -I dt.
  // P <- Phi P Phi^T, done block-row then block-column to use the sparsity.
  const Matrix3d A = -R * skew(f) * dt;
  const Matrix3d B = -R * dt;
  const Matrix3d C = Matrix3d::Identity() - skew(w) * dt;
  using Rows = Eigen::Matrix<double, 3, kStateDim>;
  const Rows Pp = P_.middleRows<3>(kP), Pv = P_.middleRows<3>(kV), Pt = P_.middleRows<3>(kTheta),
             Pg = P_.middleRows<3>(kBg), Pa = P_.middleRows<3>(kBa);
  P_.middleRows<3>(kP) = Pp + dt * Pv;
  P_.middleRows<3>(kV) = Pv + A * Pt + B * Pa;
  P_.middleRows<3>(kTheta) = C * Pt - dt * Pg;
  using Cols = Eigen::Matrix<double, kStateDim, 3>;
  const Cols Mp = P_.middleCols<3>(kP), Mv = P_.middleCols<3>(kV), Mt = P_.middleCols<3>(kTheta),
             Mg = P_.middleCols<3>(kBg), Ma = P_.middleCols<3>(kBa);
  P_.middleCols<3>(kP) = Mp + dt * Mv;
  P_.middleCols<3>(kV) = Mv + Mt * A.transpose() + Ma * B.transpose();
  P_.middleCols<3>(kTheta) = Mt * C.transpose() - dt * Mg;

  // Process noise: white noise on velocity and attitude, random walks on the biases.
  const double va = q_.accel_noise * q_.accel_noise * dt;
  const double vg = q_.gyro_noise * q_.gyro_noise * dt;
  const double wg = q_.gyro_bias_walk * q_.gyro_bias_walk * dt;
  const double wa = q_.accel_bias_walk * q_.accel_bias_walk * dt;
  for (int i = 0; i < 3; ++i) {
    P_(kV + i, kV + i) += va;
    P_(kTheta + i, kTheta + i) += vg;
    P_(kBg + i, kBg + i) += wg;
    P_(kBa + i, kBa + i) += wa;
    P_(kMw + i, kMw + i) += q_.field_walk * q_.field_walk * dt;
  }
  P_(kBp, kBp) += q_.baro_bias_walk * q_.baro_bias_walk * dt;
  // GPS error: b <- a b + w, a = exp(-dt/tau), var(w) = sigma^2 (1 - a^2).
  const double decay = std::exp(-dt / q_.gps_bias_tau_s);
  x_.b_G *= decay;
  P_.middleRows<3>(kBgps) *= decay;
  P_.middleCols<3>(kBgps) *= decay;
  for (int i = 0; i < 3; ++i) {
    P_(kBgps + i, kBgps + i) += q_.gps_bias_sigma[i] * q_.gps_bias_sigma[i] * (1.0 - decay * decay);
  }
}

void Ekf::inject(const Eigen::Matrix<double, kStateDim, 1>& dx) {
  x_.p_WB += dx.segment<3>(kP);
  x_.v_WB += dx.segment<3>(kV);
  x_.q_WB = (x_.q_WB * geometry::quat_exp(dx.segment<3>(kTheta))).normalized();
  x_.b_w += dx.segment<3>(kBg);
  x_.b_a += dx.segment<3>(kBa);
  x_.p_BG += dx.segment<3>(kPbg);
  x_.q_BM = (x_.q_BM * geometry::quat_exp(dx.segment<3>(kThetaBm))).normalized();
  x_.m_W = (x_.m_W + dx.segment<3>(kMw)).normalized();
  x_.b_p += dx[kBp];
  x_.p_BP += dx.segment<3>(kPbp);
  x_.b_G += dx.segment<3>(kBgps);
}

template <int M>
UpdateResult Ekf::update(const Eigen::Matrix<double, M, kStateDim>& H,
                         const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, M>& R,
                         double gate, const std::array<int, M>& world_axis) {
  const Eigen::Matrix<double, kStateDim, M> PHt = P_ * H.transpose();
  const Eigen::Matrix<double, M, M> S = H * PHt + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  UpdateResult res;
  if (llt.info() != Eigen::Success) return res;
  res.nis = r.dot(llt.solve(r));
  for (int i = 0; i < M; ++i) {
    if (world_axis[i] >= 0) res.position_ratio_W[world_axis[i]] = r[i] / std::sqrt(S(i, i));
  }
  if (!(res.nis <= gate)) return res;
  const Eigen::Matrix<double, kStateDim, M> K = llt.solve(PHt.transpose()).transpose();
  inject(K * r);
  // P <- P - K S K^T = P - K (H P): O(n^2 m) rather than the Joseph form's
  // O(n^3) (two 31x31 products, ten times the cost); symmetrised against
  // round-off.
  P_.noalias() -= K * PHt.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  res.accepted = true;
  return res;
}

UpdateResult Ekf::update_gps_position(const Vector3d& p_W, const Matrix3d& R, double gate) {
  const Matrix3d Rwb = x_.q_WB.toRotationMatrix();
  const Vector3d predicted = x_.p_WB + Rwb * x_.p_BG + x_.b_G;
  Eigen::Matrix<double, 3, kStateDim> H = Eigen::Matrix<double, 3, kStateDim>::Zero();
  H.middleCols<3>(kP).setIdentity();
  H.middleCols<3>(kTheta) = -Rwb * skew(x_.p_BG);
  H.middleCols<3>(kPbg) = Rwb;
  H.middleCols<3>(kBgps).setIdentity();
  return update<3>(H, p_W - predicted, R, gate, kXyz);
}

UpdateResult Ekf::update_gps_velocity(const Vector3d& v_W, const Matrix3d& R, const Vector3d& w_B,
                                      double gate, VelocityAxes axes) {
  const Matrix3d Rwb = x_.q_WB.toRotationMatrix();
  const Vector3d lever = w_B.cross(x_.p_BG);
  const Vector3d predicted = x_.v_WB + Rwb * lever;
  Eigen::Matrix<double, 3, kStateDim> H = Eigen::Matrix<double, 3, kStateDim>::Zero();
  H.middleCols<3>(kV).setIdentity();
  H.middleCols<3>(kTheta) = -Rwb * skew(lever);
  H.middleCols<3>(kPbg) = Rwb * skew(w_B);
  const Vector3d r = v_W - predicted;
  switch (axes) {
    case VelocityAxes::kHorizontal:
      return update<2>(H.topRows<2>(), r.head<2>(), R.topLeftCorner<2, 2>(), gate);
    case VelocityAxes::kVertical:
      return update<1>(H.bottomRows<1>(), r.tail<1>(), R.bottomRightCorner<1, 1>(), gate);
    case VelocityAxes::kAll:
      break;
  }
  return update<3>(H, r, R, gate);
}

UpdateResult Ekf::update_baro(double height_m, double variance, double gate) {
  const Matrix3d Rwb = x_.q_WB.toRotationMatrix();
  const double predicted = x_.p_WB.z() + (Rwb * x_.p_BP).z() + x_.b_p;
  Eigen::Matrix<double, 1, kStateDim> H = Eigen::Matrix<double, 1, kStateDim>::Zero();
  H(0, kP + 2) = 1.0;
  H.middleCols<3>(kTheta) = -(Rwb * skew(x_.p_BP)).row(2);
  H(0, kBp) = 1.0;
  H.middleCols<3>(kPbp) = Rwb.row(2);
  return update<1>(H, Eigen::Matrix<double, 1, 1>(height_m - predicted),
                   Eigen::Matrix<double, 1, 1>(variance), gate, {2});
}

UpdateResult Ekf::update_mag(const Vector3d& m_unit_M, double variance, double gate) {
  // m_M = R_BM^T R_WB^T m_W.
  const Matrix3d Rwb = x_.q_WB.toRotationMatrix();
  const Matrix3d Rbm = x_.q_BM.toRotationMatrix();
  const Vector3d m_B = Rwb.transpose() * x_.m_W;
  const Vector3d predicted = Rbm.transpose() * m_B;
  Eigen::Matrix<double, 3, kStateDim> H = Eigen::Matrix<double, 3, kStateDim>::Zero();
  // With R = R exp([d]x): R^T m ~ R^T m + [R^T m]x d.
  H.middleCols<3>(kTheta) = Rbm.transpose() * skew(m_B);
  H.middleCols<3>(kThetaBm) = skew(predicted);
  H.middleCols<3>(kMw) = Rbm.transpose() * Rwb.transpose();
  return update<3>(H, m_unit_M - predicted, Matrix3d::Identity() * variance, gate);
}

UpdateResult Ekf::update_position(const Vector3d& p_WB, const Matrix3d& R, double gate) {
  Eigen::Matrix<double, 3, kStateDim> H = Eigen::Matrix<double, 3, kStateDim>::Zero();
  H.middleCols<3>(kP).setIdentity();
  return update<3>(H, p_WB - x_.p_WB, R, gate, kXyz);
}

}  // namespace aerie::estimation
