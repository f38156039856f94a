#include "aerie/sim/battery.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::sim {

using params::Bounds;

BatteryParams BatteryParams::read(const params::Reader& r) {
  BatteryParams p;
  p.cells = static_cast<int>(r.integer("cells", Bounds::closed(1, 14)));
  p.capacity_ah = r.number("capacity_ah", Bounds::positive());
  p.series_resistance_ohm = r.number("series_resistance_ohm", Bounds::positive());
  p.polarization_resistance_ohm = r.number("polarization_resistance_ohm", Bounds::non_negative());
  p.polarization_time_constant_s = r.number("polarization_time_constant_s", Bounds::positive());
  p.cutoff_v_per_cell = r.number("cutoff_v_per_cell", Bounds::positive());
  const auto table = r.number_list("ocv_per_cell", 4, Bounds::non_negative());
  if (table.size() % 2 != 0) r.fail("ocv_per_cell", "expected pairs of [soc, volts]");
  p.ocv_per_cell.clear();  // the file's table replaces the default's
  for (size_t i = 0; i < table.size(); i += 2) p.ocv_per_cell.emplace_back(table[i], table[i + 1]);
  if (p.ocv_per_cell.front().first != 0.0 || p.ocv_per_cell.back().first != 1.0) {
    r.fail("ocv_per_cell", "the table must start at soc 0 and end at soc 1");
  }
  for (size_t i = 1; i < p.ocv_per_cell.size(); ++i) {
    if (p.ocv_per_cell[i].first <= p.ocv_per_cell[i - 1].first ||
        p.ocv_per_cell[i].second < p.ocv_per_cell[i - 1].second) {
      r.fail("ocv_per_cell", "soc must increase and the voltage must not decrease along the table");
    }
  }
  r.finish();
  return p;
}

ChargerParams ChargerParams::read(const params::Reader& r) {
  ChargerParams c;
  c.current_a = r.number("current_a", Bounds::positive());
  c.voltage_per_cell_v = r.number("voltage_per_cell_v", Bounds::positive());
  c.termination_current_a = r.number("termination_current_a", Bounds::positive());
  if (c.termination_current_a >= c.current_a) {
    r.fail("termination_current_a", "must be below current_a");
  }
  r.finish();
  return c;
}

Battery::Battery(BatteryParams params, double state_of_charge)
    : p_(std::move(params)),
      capacity_ah_(p_.capacity_ah),
      charge_ah_(std::clamp(state_of_charge, 0.0, 1.0) * p_.capacity_ah) {
  terminal_v_ = open_circuit_voltage();
}

double Battery::ocv_at(double soc) const {
  const auto& t = p_.ocv_per_cell;
  soc = std::clamp(soc, 0.0, 1.0);
  auto it = std::lower_bound(t.begin(), t.end(), soc,
                             [](const auto& e, double s) { return e.first < s; });
  if (it == t.begin()) return t.front().second * p_.cells;
  const auto& hi = *it;
  const auto& lo = *std::prev(it);
  const double f = (soc - lo.first) / (hi.first - lo.first);
  return (lo.second + f * (hi.second - lo.second)) * p_.cells;
}

double Battery::open_circuit_voltage() const {
  return ocv_at(state_of_charge());
}

bool Battery::empty() const {
  return charge_ah_ <= 0.0 || terminal_v_ < p_.cutoff_v_per_cell * p_.cells;
}

void Battery::integrate(double current_a, double dt_s) {
  current_a_ = current_a;
  charge_ah_ = std::clamp(charge_ah_ - current_a * dt_s / 3600.0, 0.0, capacity_ah_);
  // Exact update of the R1-C1 branch for a current held over the step.
  const double decay = std::exp(-dt_s / p_.polarization_time_constant_s);
  polarization_v_ =
      polarization_v_ * decay + p_.polarization_resistance_ohm * current_a * (1.0 - decay);
  terminal_v_ = open_circuit_voltage() - polarization_v_ - series_resistance() * current_a;
}

double Battery::discharge(double power_w, double dt_s) {
  const double e = open_circuit_voltage() - polarization_v_;
  const double r0 = series_resistance();
  // P = (E - I R0) I  =>  I = (E - sqrt(E^2 - 4 R0 P)) / (2 R0)
  const double disc = e * e - 4.0 * r0 * std::max(0.0, power_w);
  double current = 0.0;
  if (disc < 0.0 || e <= 0.0) {
    browned_out_ = true;
    current = std::max(0.0, e) / (2.0 * r0);  // the maximum power point
  } else {
    current = (e - std::sqrt(disc)) / (2.0 * r0);
  }
  if (charge_ah_ <= 0.0) {
    browned_out_ = true;
    current = 0.0;
  }
  integrate(current, dt_s);
  return current;
}

msgs::ChargerState Battery::charge(const ChargerParams& c, double dt_s) {
  const double e = open_circuit_voltage() - polarization_v_;
  const double r0 = series_resistance();
  const double v_cv = c.voltage_per_cell_v * p_.cells;
  // Constant current unless that would push the terminal above the CV limit.
  double current = c.current_a;
  msgs::ChargerState state = msgs::ChargerState::kConstantCurrent;
  if (e + current * r0 >= v_cv) {
    current = std::max(0.0, (v_cv - e) / r0);
    state = msgs::ChargerState::kConstantVoltage;
  }
  if (current < c.termination_current_a && state == msgs::ChargerState::kConstantVoltage) {
    rest(dt_s);
    return msgs::ChargerState::kFull;
  }
  browned_out_ = false;
  integrate(-current, dt_s);
  return state;
}

void Battery::rest(double dt_s) {
  integrate(0.0, dt_s);
}

void Battery::lose_capacity(double fraction) {
  const double lost = std::clamp(fraction, 0.0, 1.0) * capacity_ah_;
  capacity_ah_ -= lost;
  charge_ah_ = std::clamp(charge_ah_ - lost, 0.0, capacity_ah_);
  terminal_v_ = open_circuit_voltage() - polarization_v_ - series_resistance() * current_a_;
}

}  // namespace aerie::sim
