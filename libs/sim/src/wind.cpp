#include "aerie/sim/wind.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::sim {

WindField::WindField(const WindParams& p, Rng rng)
    : p_(p), rng_(std::move(rng)), direction_(p.initial_direction_rad) {
  set_weather(p.mean_speed_mps, p.turbulence);
  for (int i = 0; i < 3; ++i) turbulence_n_[i] = rng_.normal();
}

void WindField::set_weather(double mean_speed_mps, double turbulence) {
  mean_speed_ = mean_speed_mps;
  constexpr double kFeetPerMetre = 3.28084;
  const double h_ft = std::max(1.0, p_.reference_height_m * kFeetPerMetre);
  const double base = 0.177 + 0.000823 * h_ft;
  const double sigma_w = 0.1 * mean_speed_mps * turbulence;
  const double sigma_uv = sigma_w / std::pow(base, 0.4);
  const double l_w = h_ft / kFeetPerMetre;
  const double l_uv = h_ft / std::pow(base, 1.2) / kFeetPerMetre;
  sigma_ = Eigen::Vector3d(sigma_uv, sigma_uv, sigma_w);
  // Correlation time L / V; a floor of 1 m/s keeps light winds from freezing.
  const double v = std::max(1.0, mean_speed_mps);
  tau_ = Eigen::Vector3d(l_uv / v, l_uv / v, l_w / v);
}

void WindField::resume_at(double t_s, double direction_rad) {
  t_s_ = t_s;
  direction_ = direction_rad;
  step(0.0);  // the schedule's weather at t_s; a zero step draws nothing that matters
}

void WindField::step(double dt) {
  t_s_ += dt;
  const auto& sch = p_.schedule;
  if (!sch.empty() && t_s_ >= sch.front().at_s) {
    // Piecewise linear between the schedule's points, the last one held.
    size_t k = 0;
    while (k + 1 < sch.size() && sch[k + 1].at_s <= t_s_) ++k;
    double v = sch[k].mean_speed_mps, turb = sch[k].turbulence;
    if (k + 1 < sch.size()) {
      const double a = (t_s_ - sch[k].at_s) / (sch[k + 1].at_s - sch[k].at_s);
      v += a * (sch[k + 1].mean_speed_mps - v);
      turb += a * (sch[k + 1].turbulence - turb);
    }
    set_weather(v, turb);
  }
  direction_ += p_.direction_walk_radps * std::sqrt(dt) * rng_.normal();
  for (int i = 0; i < 3; ++i) {
    const double a = std::exp(-dt / tau_[i]);
    turbulence_n_[i] = a * turbulence_n_[i] + std::sqrt(1.0 - a * a) * rng_.normal();
  }
}

Eigen::Vector3d WindField::velocity_W() const {
  const Eigen::Vector3d along(std::cos(direction_), std::sin(direction_), 0.0);
  const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
  const Eigen::Vector3d turb = sigma_.cwiseProduct(turbulence_n_);
  return along * (mean_speed_ + turb.x()) + across * turb.y() +
         Eigen::Vector3d(0.0, 0.0, turb.z()) + gust_W_;
}

}  // namespace aerie::sim
