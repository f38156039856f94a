#include "aerie/sim/wind.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::sim {

WindField::WindField(const WindParams& p, Rng rng)
    : p_(p), rng_(std::move(rng)), direction_(p.initial_direction_rad) {
  constexpr double kFeetPerMetre = 3.28084;
  const double h_ft = std::max(1.0, p.reference_height_m * kFeetPerMetre);
  const double base = 0.177 + 0.000823 * h_ft;
  const double sigma_w = 0.1 * p.mean_speed_mps * p.turbulence;
  const double sigma_uv = sigma_w / std::pow(base, 0.4);
  const double l_w = h_ft / kFeetPerMetre;
  const double l_uv = h_ft / std::pow(base, 1.2) / kFeetPerMetre;
  sigma_ = Eigen::Vector3d(sigma_uv, sigma_uv, sigma_w);
  // Correlation time L / V; a floor of 1 m/s keeps light winds from freezing.
  const double v = std::max(1.0, p.mean_speed_mps);
  tau_ = Eigen::Vector3d(l_uv / v, l_uv / v, l_w / v);
  for (int i = 0; i < 3; ++i) turbulence_uvw_[i] = sigma_[i] * rng_.normal();
}

void WindField::step(double dt) {
  direction_ += p_.direction_walk_radps * std::sqrt(dt) * rng_.normal();
  for (int i = 0; i < 3; ++i) {
    const double a = std::exp(-dt / tau_[i]);
    turbulence_uvw_[i] =
        a * turbulence_uvw_[i] + sigma_[i] * std::sqrt(1.0 - a * a) * rng_.normal();
  }
}

Eigen::Vector3d WindField::velocity_W() const {
  const Eigen::Vector3d along(std::cos(direction_), std::sin(direction_), 0.0);
  const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
  return along * (p_.mean_speed_mps + turbulence_uvw_.x()) + across * turbulence_uvw_.y() +
         Eigen::Vector3d(0.0, 0.0, turbulence_uvw_.z()) + gust_W_;
}

}  // namespace aerie::sim
