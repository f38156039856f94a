#include "aerie/estimation/mag_calibration.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace aerie::estimation {

std::optional<HardIronFit> fit_hard_iron(const std::vector<Eigen::Vector3d>& m) {
  if (m.size() < 10) return std::nullopt;
  // Normal equations of the linear model, accumulated without a big matrix.
  Eigen::Matrix4d N = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : m) mean += s;
  mean /= static_cast<double>(m.size());
  for (const auto& s0 : m) {
    const Eigen::Vector3d s = s0 - mean;  // centred for conditioning
    const Eigen::Vector4d a(2 * s.x(), 2 * s.y(), 2 * s.z(), 1.0);
    N += a * a.transpose();
    b += a * s.squaredNorm();
  }
  // A centre is determined only if the samples spread in all three axes.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(N.topLeftCorner<3, 3>());
  if (spread.eigenvalues()(0) < 1e-6 * spread.eigenvalues()(2)) return std::nullopt;
  const Eigen::Vector4d x = N.ldlt().solve(b);
  const Eigen::Vector3d c = x.head<3>();
  const double r2 = x(3) + c.squaredNorm();
  if (!(r2 > 0.0)) return std::nullopt;
  HardIronFit fit{c + mean, std::sqrt(r2), 0.0};
  double ss = 0.0;
  for (const auto& s : m) {
    const double e = (s - fit.offset).norm() - fit.radius;
    ss += e * e;
  }
  fit.rms_residual = std::sqrt(ss / static_cast<double>(m.size()));
  return fit;
}

}  // namespace aerie::estimation
