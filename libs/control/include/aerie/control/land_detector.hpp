#pragma once
/// Touchdown detection during a commanded descent. The paper's rule (§7.5) is
/// height above the pad < 0.3 m and |v_z| < 0.1 m/s; the height comes from the
/// state estimate, whose vertical error can exceed 0.3 m (GPS, barometer
/// drift), so a vehicle sitting on the ground could wait forever. The second
/// rule catches that case the way autopilots' land detectors do: the
/// vehicle has stopped descending while the controller asks for well under
/// hover thrust (the ground holds it). Either must hold for `hold_s`.

#include "aerie/msgs/state_estimate.hpp"

namespace aerie::control {

struct LandDetectorParams {
  double max_height_m = 0.3;            ///< paper §7.5
  double max_vertical_speed_mps = 0.1;  ///< paper §7.5
  double low_thrust_fraction = 0.8;     ///< of hover thrust
  double hold_s = 0.5;
};

class LandDetector {
 public:
  explicit LandDetector(const LandDetectorParams& p = {}) : p_(p) {}

  /// One step of `dt`; `pad_z_m` the pad's height in W, `thrust_mps2` the
  /// commanded collective, `hover_mps2` the hover thrust. Returns landed.
  bool update(double dt, const msgs::StateEstimate& s, double pad_z_m, double thrust_mps2,
              double hover_mps2);
  void reset() { held_s_ = 0.0; }

 private:
  LandDetectorParams p_;
  double held_s_ = 0.0;
};

}  // namespace aerie::control
