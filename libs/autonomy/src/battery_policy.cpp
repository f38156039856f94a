#include "aerie/autonomy/battery_policy.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::autonomy {

double BatteryMonitor::soc_from_rest_voltage(double v_cell) const {
  const auto& t = p_.ocv_per_cell;  // soc0, v0, soc1, v1, ...
  if (t.size() < 4) return 0.5;
  if (v_cell <= t[1]) return t[0];
  for (size_t i = 2; i + 1 < t.size(); i += 2) {
    if (v_cell <= t[i + 1]) {
      const double f = (v_cell - t[i - 1]) / std::max(1e-9, t[i + 1] - t[i - 1]);
      return t[i - 2] + f * (t[i] - t[i - 2]);
    }
  }
  return t[t.size() - 2];
}

void BatteryMonitor::update(Timestamp t, const std::optional<msgs::BatteryStatus>& battery,
                            const std::optional<msgs::ChargerStatus>& charger, bool flying) {
  const double capacity_as = p_.capacity_ah * 3600.0;
  if (battery && (!last_battery_t_ || battery->t > *last_battery_t_)) {
    v_cell_ = battery->voltage_v / p_.cells;
    // The sag of the Thevenin model: R0 I now, plus the R1 || C1 branch
    // that follows the current with its time constant (so a load that has
    // just dropped does not look like an empty pack while it relaxes).
    const double current = std::max(0.0, battery->current_a);
    const double dt = last_battery_t_ ? (battery->t - *last_battery_t_).seconds() : 0.0;
    if (last_battery_t_) {
      const double decay = std::exp(-dt / p_.polarization_time_constant_s);
      polarization_v_ =
          polarization_v_ * decay + p_.polarization_resistance_ohm * current * (1.0 - decay);
    } else {
      // First sample: assume the load has been steady.
      polarization_v_ = p_.polarization_resistance_ohm * current;
    }
    v_rest_cell_ =
        (battery->voltage_v + current * p_.series_resistance_ohm + polarization_v_) / p_.cells;
    if (!soc_) {
      soc_ = soc_from_rest_voltage(v_rest_cell_);
    } else {
      // Coulomb counting of the discharge (the charger's current is counted below).
      *soc_ -= current * dt / capacity_as;
    }
    if (flying) {
      const double power = battery->voltage_v * battery->current_a;
      // 20 s moving mean of the flight power.
      const double a = flight_power_w_ == 0.0 ? 1.0 : 1.0 - std::exp(-dt / 20.0);
      flight_power_w_ += a * (power - flight_power_w_);
    }
    last_battery_t_ = battery->t;
  }
  if (charger && (!last_charger_t_ || charger->t > *last_charger_t_)) {
    if (soc_ && last_charger_t_) {
      const double dt = (charger->t - *last_charger_t_).seconds();
      *soc_ += std::max(0.0, charger->current_a) * dt / capacity_as;
    }
    if (charger->state == msgs::ChargerState::kFull) soc_ = 1.0;
    last_charger_t_ = charger->t;
  }
  (void)t;
  if (soc_) {
    soc_ = std::clamp(*soc_, 0.0, 1.0);
    min_soc_ = std::min(min_soc_, *soc_);
  }
}

BatteryAssessment BatteryPolicy::assess(Timestamp t, const BatteryMonitor& m,
                                        double distance_home_m, double height_m) {
  BatteryAssessment a;
  if (!m.known()) return a;
  // Time to get home, down to the approach altitude, then search and land;
  // at the measured flight power.
  const double time_s = distance_home_m / return_speed_mps_ +
                        std::abs(height_m - approach_altitude_m_) / 1.0 + p_.search_allowance_s +
                        p_.landing_allowance_s;
  const double energy_wh_full = p_.capacity_ah * p_.cells * 3.7;
  a.needed_fraction = m.flight_power_w() * time_s / 3600.0 / energy_wh_full;
  a.low = m.soc() - a.needed_fraction < p_.reserve_fraction;
  const bool low_voltage = m.compensated_voltage_per_cell() > 0.0 &&
                           m.compensated_voltage_per_cell() < p_.critical_v_per_cell;
  if (low_voltage) {
    if (!low_voltage_since_) low_voltage_since_ = t;
  } else {
    low_voltage_since_.reset();
  }
  a.critical = m.soc() < p_.critical_fraction ||
               (low_voltage_since_ && (t - *low_voltage_since_).seconds() >= 2.0);
  return a;
}

}  // namespace aerie::autonomy
