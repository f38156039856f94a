#pragma once
/// Can the vehicle hold its position? The test the health monitor and the
/// scripted pilot of `aerie fly` share: the horizontal tracking error
/// (reference to estimate) above `max_error_m`, while not closing in on the
/// reference at `closing_mps` (the error's shrink rate, low-passed over
/// `closing_tau_s`), for `time_s` in a row, or at once beyond `far_error_m`
/// while still being carried away. After a gust the vehicle is off track too, but flies
/// back and the test does not trip; in a wind beyond its limit
/// (docs/reliability.md) it cannot, and the test trips.

#include <Eigen/Core>

#include "aerie/autonomy/autonomy_params.hpp"

namespace aerie::autonomy {

class PositionHoldMonitor {
 public:
  explicit PositionHoldMonitor(const PositionHoldParams& p) : p_(p) {}

  /// One step of `dt` s; `tracking` false when no reference is being flown
  /// (on the ground, the emergency controller). True when the position is
  /// not held.
  bool update(double dt, const Eigen::Vector2d& ref_xy, const Eigen::Vector2d& est_xy,
              bool tracking);
  /// Starts over (a new phase gets its own chance).
  void rearm() { losing_s_ = 0.0; }
  /// The largest tracking error seen [m].
  [[nodiscard]] double worst_m() const { return worst_m_; }
  [[nodiscard]] const PositionHoldParams& params() const { return p_; }

 private:
  PositionHoldParams p_;
  double last_off_m_ = -1.0;  ///< the last step's error (< 0: not tracking)
  double closing_mps_ = 0.0;
  double losing_s_ = 0.0;
  double worst_m_ = 0.0;
};

}  // namespace aerie::autonomy
