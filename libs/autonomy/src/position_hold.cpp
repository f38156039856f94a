#include "aerie/autonomy/position_hold.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::autonomy {

bool PositionHoldMonitor::update(double dt, const Eigen::Vector2d& ref_xy,
                                 const Eigen::Vector2d& est_xy, bool tracking) {
  const double off = (ref_xy - est_xy).norm();
  // A reference that jumps (the error changes by more than max_error_m in
  // one step: no wind moves the vehicle that fast) is a new reference, not
  // a drift: the test starts over from it.
  if (last_off_m_ >= 0.0 && std::abs(off - last_off_m_) > p_.max_error_m) {
    last_off_m_ = -1.0;
    closing_mps_ = 0.0;
    losing_s_ = 0.0;
  }
  const double rate = last_off_m_ >= 0.0 && tracking ? (last_off_m_ - off) / dt : 0.0;
  closing_mps_ += (rate - closing_mps_) * std::min(1.0, dt / p_.closing_tau_s);
  last_off_m_ = tracking ? off : -1.0;
  if (tracking) worst_m_ = std::max(worst_m_, off);
  const bool losing = tracking && off > p_.max_error_m && closing_mps_ < p_.closing_mps;
  losing_s_ = losing ? losing_s_ + dt : 0.0;
  // Blown this far off and still being carried away, the position is lost
  // however short the time: a stronger wind trips sooner.
  const bool carried_far = tracking && off > p_.far_error_m && closing_mps_ < 0.0;
  return losing_s_ >= p_.time_s || carried_far;
}

}  // namespace aerie::autonomy
