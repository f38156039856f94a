#include "aerie/estimation/vibration.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::estimation {

void VibrationMonitor::add(const Eigen::Vector3d& f_B, const Eigen::Vector3d& w_B, double dt_s) {
  if (!f_B.allFinite() || !w_B.allFinite() || !(dt_s > 0.0)) return;
  if (last_f_ && last_w_) {
    const double alpha = dt_s / (p_.time_s + dt_s);
    const bool warm = seen_s_ >= p_.time_s;
    const auto counted = [&](double square, double mean) {
      return warm ? std::min(square, p_.clip * mean) : square;
    };
    accel_ms_ += alpha * (counted((f_B - *last_f_).squaredNorm() / 3.0, accel_ms_) - accel_ms_);
    gyro_ms_ += alpha * (counted((w_B - *last_w_).squaredNorm() / 3.0, gyro_ms_) - gyro_ms_);
    period_s_ = seen_s_ == 0.0 ? dt_s : period_s_ + alpha * (dt_s - period_s_);
    seen_s_ += dt_s;
  }
  last_f_ = f_B;
  last_w_ = w_B;
}

double VibrationMonitor::accel_density() const {
  // A difference of two independent draws has twice the variance of one.
  return seen_s_ < p_.time_s ? 0.0 : std::sqrt(0.5 * accel_ms_ * period_s_);
}

double VibrationMonitor::gyro_density() const {
  return seen_s_ < p_.time_s ? 0.0 : std::sqrt(0.5 * gyro_ms_ * period_s_);
}

double VibrationMonitor::choose(double model, double measured) const {
  return measured > p_.ratio * model ? measured : model;
}

void VibrationMonitor::reset() { *this = VibrationMonitor(p_); }

}  // namespace aerie::estimation
