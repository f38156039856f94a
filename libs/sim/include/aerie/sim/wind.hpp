#pragma once
/// Wind at the vehicle: a mean wind whose direction performs a random walk
/// (the paper's 200-landing SITL experiment, §8.1: "a random wind force
/// averaging 30 km/h modeled as a random walk for the wind direction"), plus
/// turbulence and scheduled gusts.
///
/// Turbulence follows the low-altitude Dryden model of MIL-F-8785C /
/// MIL-HDBK-1797 in its first-order (Gauss-Markov) form per axis: with W the
/// mean wind speed and h the height [ft in the standard, converted here],
///   sigma_w = 0.1 W,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
///   L_w = h,          L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
/// and correlation times L / V with V the mean wind speed (a hovering vehicle
/// sees the air move past at the wind speed). The along-wind (u) and
/// cross-wind (v) components are aligned with the mean wind. `turbulence`
/// scales the intensities (0 = none, 1 = the standard's values). Each process
/// is stepped with its exact discretisation, so any step length is valid.

#include <Eigen/Core>
#include <vector>

#include "aerie/core/random.hpp"

namespace aerie::sim {

/// A point of the weather over a long run: from `at_s` on (linearly towards
/// the next point) the mean wind speed and turbulence scale.
struct WindSchedulePoint {
  double at_s = 0.0;
  double mean_speed_mps = 0.0;
  double turbulence = 0.0;
};

struct WindParams {
  double mean_speed_mps = 0.0;         ///< before the schedule's first point, or always without one
  double initial_direction_rad = 0.0;  ///< direction the wind blows towards, from east, CCW
  double direction_walk_radps = 0.05;  ///< random-walk intensity of the direction [rad/sqrt(s)]
  double turbulence = 0.0;             ///< intensity scale
  double reference_height_m = 10.0;    ///< height for the Dryden scales
  /// The weather changing over the run (times increasing); empty: constant.
  std::vector<WindSchedulePoint> schedule;
};

class WindField {
 public:
  WindField(const WindParams& p, Rng rng);

  /// Advances the random processes by dt [s].
  void step(double dt);
  /// Continues a field stopped at `t_s` with the mean direction it had then
  /// (a resumed run); the turbulence starts afresh from this generator.
  void resume_at(double t_s, double direction_rad);
  /// Adds a gust to the wind (until it is set again to zero).
  void set_gust(const Eigen::Vector3d& gust_W) { gust_W_ = gust_W; }

  /// Wind velocity now, in W [m/s].
  [[nodiscard]] Eigen::Vector3d velocity_W() const;
  [[nodiscard]] double direction_rad() const { return direction_; }
  [[nodiscard]] const WindParams& params() const { return p_; }

  /// Standard deviations and correlation times of the turbulence.
  [[nodiscard]] Eigen::Vector3d sigma_uvw() const { return sigma_; }
  [[nodiscard]] Eigen::Vector3d tau_uvw() const { return tau_; }
  /// The mean speed now (the schedule's, when there is one) [m/s].
  [[nodiscard]] double mean_speed_mps() const { return mean_speed_; }

 private:
  /// Sets the mean speed and turbulence scale, and the Dryden scales they give.
  void set_weather(double mean_speed_mps, double turbulence);

  WindParams p_;
  Rng rng_;
  double direction_;
  double t_s_ = 0.0;
  double mean_speed_ = 0.0;
  Eigen::Vector3d turbulence_n_ = Eigen::Vector3d::Zero();  ///< unit-variance processes
  Eigen::Vector3d sigma_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d gust_W_ = Eigen::Vector3d::Zero();
};

}  // namespace aerie::sim
