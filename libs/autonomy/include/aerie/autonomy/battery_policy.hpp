#pragma once
/// The battery as the engine sees it: a state of charge counted from the
/// measured current (started from the rest voltage through the cells'
/// open-circuit curve, reset to full when the charger says so), the mean
/// power of flight, the load-compensated cell voltage, and the policy on them:
///   low       the charge left no longer covers flying home (distance over the
///             return speed, which the position controller holds in any wind
///             the vehicle can fly in), descending, searching and landing, at
///             the measured mean flight power, plus the reserve -- the mission
///             must end now. The wind enters through that measured power: the
///             vehicle has been fighting the same wind it will fly home in.
///   critical  below the critical fraction, or the cell voltage with the
///             sag of the load added back (the pack's Thevenin model: R0 and
///             the R1 || C1 polarisation) below its floor for 2 s -- land
///             where you are. Compensating the sag keeps a heavy but healthy
///             load from looking like an empty pack (PX4 does the same), while
///             a damaged cell, whose resistance has grown, still shows.

#include <optional>

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/msgs/sensors.hpp"

namespace aerie::autonomy {

class BatteryMonitor {
 public:
  explicit BatteryMonitor(const BatteryPolicyParams& p) : p_(p) {}

  /// One tick: the latest battery and charger reports.
  void update(Timestamp t, const std::optional<msgs::BatteryStatus>& battery,
              const std::optional<msgs::ChargerStatus>& charger, bool flying);

  [[nodiscard]] bool known() const { return soc_.has_value(); }
  [[nodiscard]] double soc() const { return soc_.value_or(0.0); }
  [[nodiscard]] double min_soc() const { return min_soc_; }
  void reset_min_soc() { min_soc_ = soc(); }
  /// Continues from a count kept in storage (after a restart).
  void restore(double soc) { soc_ = soc; }
  [[nodiscard]] double flight_power_w() const { return flight_power_w_; }
  [[nodiscard]] double voltage_per_cell() const { return v_cell_; }
  /// The cell voltage with the I*R sag of the present load added back.
  [[nodiscard]] double compensated_voltage_per_cell() const { return v_rest_cell_; }
  /// State of charge of a resting cell at `v_cell` volts (the OCV table).
  [[nodiscard]] double soc_from_rest_voltage(double v_cell) const;

 private:
  BatteryPolicyParams p_;
  std::optional<double> soc_;
  double min_soc_ = 1.0;
  double flight_power_w_ = 0.0;
  double v_cell_ = 0.0;
  double v_rest_cell_ = 0.0;
  double polarization_v_ = 0.0;  ///< the model's R1 || C1 voltage [V]
  std::optional<Timestamp> last_battery_t_, last_charger_t_;
};

struct BatteryAssessment {
  double needed_fraction = 0.0;  ///< to fly home, search and land
  bool low = false;
  bool critical = false;
};

class BatteryPolicy {
 public:
  explicit BatteryPolicy(const BatteryPolicyParams& p, double return_speed_mps,
                         double approach_altitude_m)
      : p_(p), return_speed_mps_(return_speed_mps), approach_altitude_m_(approach_altitude_m) {}

  /// `distance_home_m` horizontal, `height_m` above home.
  [[nodiscard]] BatteryAssessment assess(Timestamp t, const BatteryMonitor& m,
                                         double distance_home_m, double height_m);

 private:
  BatteryPolicyParams p_;
  double return_speed_mps_, approach_altitude_m_;
  std::optional<Timestamp> low_voltage_since_;
};

}  // namespace aerie::autonomy
