#pragma once
/// LiPo battery and its CC-CV charger.
///
/// The pack is a Thevenin equivalent circuit: an open-circuit voltage that
/// depends on the state of charge (a per-cell table), a series resistance R0
/// (instant sag under load) and one R1-C1 polarisation branch (the slower
/// recovery after a load step). The motors and avionics draw electrical
/// power; the current follows from P = V_terminal I.
///
/// The charger is the on-board balance charger of the paper (§3.1, CRC C6S)
/// fed through the leg contacts: constant current until the terminal voltage
/// reaches the per-cell charge voltage, then constant voltage until the
/// current falls to the termination current, then off (full).

#include <utility>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/msgs/sensors.hpp"

namespace aerie::sim {

struct BatteryParams {
  friend bool operator==(const BatteryParams&, const BatteryParams&) = default;
  int cells = 3;
  double capacity_ah = 6.2;
  double series_resistance_ohm = 0.03;         ///< R0 of the pack
  double polarization_resistance_ohm = 0.015;  ///< R1 of the pack
  double polarization_time_constant_s = 30.0;  ///< R1 C1
  double cutoff_v_per_cell = 3.0;              ///< empty below this terminal voltage
  /// Open-circuit voltage of one cell vs state of charge: (soc, volts), soc ascending 0..1.
  std::vector<std::pair<double, double>> ocv_per_cell{
      {0.0, 3.27},  {0.05, 3.61}, {0.10, 3.69}, {0.20, 3.73}, {0.30, 3.77}, {0.40, 3.79},
      {0.50, 3.82}, {0.60, 3.87}, {0.70, 3.92}, {0.80, 3.97}, {0.90, 4.06}, {1.0, 4.20}};

  [[nodiscard]] static BatteryParams read(const params::Reader& section);
};

struct ChargerParams {
  friend bool operator==(const ChargerParams&, const ChargerParams&) = default;
  double current_a = 4.0;               ///< constant-current phase
  double voltage_per_cell_v = 4.2;      ///< constant-voltage phase
  double termination_current_a = 0.31;  ///< C/20

  [[nodiscard]] static ChargerParams read(const params::Reader& section);
};

class Battery {
 public:
  Battery(BatteryParams params, double state_of_charge);

  /// Delivers `power_w` for `dt_s`. Returns the current drawn [A]. If the pack
  /// cannot deliver that power at all, it delivers its maximum and
  /// `browned_out()` becomes true.
  double discharge(double power_w, double dt_s);
  /// Draws a constant current for `dt_s` (test benches, bench discharges).
  void discharge_current(double current_a, double dt_s) { integrate(current_a, dt_s); }
  /// One charger step of `dt_s` (the charger also powers the avionics, so the
  /// battery sees only the charge current). Returns the charger's state.
  msgs::ChargerState charge(const ChargerParams& charger, double dt_s);
  /// Rests without load (the polarisation relaxes).
  void rest(double dt_s);

  /// Sudden loss of a fraction of the rated capacity, with the charge it held.
  void lose_capacity(double fraction);
  /// Series resistance on top of the pack's own (a fault) [ohm].
  void set_added_resistance(double ohm) { added_resistance_ohm_ = ohm; }

  [[nodiscard]] double state_of_charge() const { return charge_ah_ / capacity_ah_; }
  [[nodiscard]] double charge_ah() const { return charge_ah_; }
  [[nodiscard]] double capacity_ah() const { return capacity_ah_; }
  [[nodiscard]] double open_circuit_voltage() const;
  [[nodiscard]] double terminal_voltage() const { return terminal_v_; }
  /// Positive when discharging.
  [[nodiscard]] double current() const { return current_a_; }
  [[nodiscard]] bool empty() const;
  [[nodiscard]] bool browned_out() const { return browned_out_; }
  [[nodiscard]] const BatteryParams& params() const { return p_; }

 private:
  void integrate(double current_a, double dt_s);
  double ocv_at(double soc) const;

  BatteryParams p_;
  [[nodiscard]] double series_resistance() const {
    return p_.series_resistance_ohm + added_resistance_ohm_;
  }

  double capacity_ah_;
  double charge_ah_;
  double added_resistance_ohm_ = 0.0;
  double polarization_v_ = 0.0;
  double terminal_v_ = 0.0;
  double current_a_ = 0.0;
  bool browned_out_ = false;
};

}  // namespace aerie::sim
