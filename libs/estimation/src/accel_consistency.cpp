#include "aerie/estimation/accel_consistency.hpp"

#include <cmath>

namespace aerie::estimation {

void AccelConsistency::add(HeightSource source, Timestamp t, double ratio) {
  if (!std::isfinite(ratio)) return;
  Channel& c = channels_[static_cast<size_t>(source)];
  const double dt = c.seen ? std::max(0.0, (t - c.last).seconds()) : 0.0;
  const double alpha = dt / (p_.time_s + dt);  // the first sample only starts the clock
  c.mean += alpha * (ratio - c.mean);
  c.last = t;
  c.seen = true;
  // Two fresh sources beyond the ratio with one sign.
  int up = 0, down = 0;
  for (const Channel& o : channels_) {
    if (!o.seen || (t - o.last).seconds() > 2.0 * p_.time_s) continue;
    if (o.mean > p_.ratio) ++up;
    if (o.mean < -p_.ratio) ++down;
  }
  if (up >= 2 || down >= 2) {
    tripped_ = true;
    tripped_at_ = t;
  }
}

bool AccelConsistency::inconsistent(Timestamp now) const {
  return tripped_ && (now - tripped_at_).seconds() <= p_.probation_s;
}

double AccelConsistency::mean_ratio(HeightSource source) const {
  return channels_[static_cast<size_t>(source)].mean;
}

void AccelConsistency::reset() {
  channels_ = {};
  tripped_ = false;
}

}  // namespace aerie::estimation
