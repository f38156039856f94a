#include "aerie/control/land_detector.hpp"

#include <cmath>

namespace aerie::control {

bool LandDetector::update(double dt, const msgs::StateEstimate& s, double pad_z_m,
                          double thrust_mps2, double hover_mps2) {
  const bool still = std::abs(s.v_WB.z()) < p_.max_vertical_speed_mps;
  const bool low = s.p_WB.z() - pad_z_m < p_.max_height_m;
  const bool held_by_ground = thrust_mps2 < p_.low_thrust_fraction * hover_mps2;
  held_s_ = still && (low || held_by_ground) ? held_s_ + dt : 0.0;
  return held_s_ >= p_.hold_s;
}

}  // namespace aerie::control
