#pragma once
// Shared set-up of the closed-loop SITL tests: the default vehicle, scenario
// and missions from config/.

#include <string>
#include <vector>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::testing {

inline std::string config_file(const std::string& rel) {
  return std::string(AERIE_SOURCE_DIR) + "/config/" + rel;
}

inline runtime::VehicleConfig vehicle() {
  return runtime::load_vehicle_config(config_file("vehicles/pelican.yaml")).value();
}

inline sim::Scenario scenario(const std::vector<std::string>& overrides = {}) {
  return sim::load_scenario(config_file("scenarios/default.yaml"), overrides).value();
}

inline guidance::MissionSpec mission(const std::string& name) {
  return guidance::load_mission_file(config_file("missions/" + name + ".yaml")).value();
}

/// Frequency (rad/s) where the response computed from a sampled step
/// response y(t) (unit or not; y settles to y_inf) falls to -3 dB:
/// H(jw) = jw int_0^T y e^{-jwt} dt + y_inf e^{-jwT}, normalised by y_inf.
inline double bandwidth_from_step(const std::vector<double>& y, double dt, double w_max) {
  const double y_inf = y.back();
  const double T = dt * static_cast<double>(y.size());
  double prev_w = 0.0, prev_gain = 1.0;
  for (double w = 0.05; w < w_max; w *= 1.01) {
    double re = 0.0, im = 0.0;  // int y e^{-jwt} dt (trapezoid)
    for (size_t k = 0; k < y.size(); ++k) {
      const double t = dt * static_cast<double>(k);
      const double wt = (k == 0 || k + 1 == y.size()) ? 0.5 * dt : dt;
      re += y[k] * std::cos(w * t) * wt;
      im -= y[k] * std::sin(w * t) * wt;
    }
    // H = jw (re + j im) + y_inf (cos wT - j sin wT)
    const double h_re = -w * im + y_inf * std::cos(w * T);
    const double h_im = w * re - y_inf * std::sin(w * T);
    const double gain = std::hypot(h_re, h_im) / std::abs(y_inf);
    if (gain < 1.0 / std::sqrt(2.0)) {
      // Interpolate the crossing in log frequency.
      const double f = (prev_gain - 1.0 / std::sqrt(2.0)) / (prev_gain - gain);
      return std::exp(std::log(prev_w) + f * (std::log(w) - std::log(prev_w)));
    }
    prev_w = w;
    prev_gain = gain;
  }
  return w_max;
}

}  // namespace aerie::testing
