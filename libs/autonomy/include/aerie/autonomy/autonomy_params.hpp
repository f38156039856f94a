#pragma once
/// Parameters of the autonomy engine: the vehicle file's `autonomy` section
/// (documented key by key in docs/autonomy.md).

#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/spiral_search.hpp"

namespace aerie::autonomy {

struct TakeoffParams {
  friend bool operator==(const TakeoffParams&, const TakeoffParams&) = default;
  double spin_s = 1.5;  ///< motors at idle before the RPM is read
  /// Idle speed the check expects: the controller's idle, 150 rad/s (the
  /// loader sets it from control.mixer.min_rotor_speed_radps).
  double nominal_rpm = 150.0 * 60.0 / (2.0 * geometry::kPi);
  double tolerance_rpm = 400.0;       ///< paper §7.3
  int attempts = 10;                  ///< paper §7.3
  double settle_s = 1.0;              ///< motors off after the check, before the still period
  double estimator_timeout_s = 10.0;  ///< for the re-initialised estimate to become valid
  int estimator_attempts = 6;         ///< re-initialisations before the takeoff fails
  double estimator_pause_s = 10.0;    ///< between them (a gust passes)
  double altitude_m = 3.0;            ///< above home
  double climb_speed_mps = 1.0;
  // A takeoff stopped on the pad by a failed check is retried after a
  // back-off that doubles from `retry_backoff_s` up to `retry_backoff_max_s`;
  // the `max_aborted_takeoffs`-th abort in a row is a persistent fault.
  double retry_backoff_s = 60.0;
  double retry_backoff_max_s = 1800.0;
  int max_aborted_takeoffs = 6;
  /// Companion mode (docs/companion.md): an autopilot beside the computer
  /// has the motors and the estimator, so there is no motor check and no
  /// re-initialisation here; the autopilot arms under offboard control,
  /// and the climb is planned once it has (set by the onboard software,
  /// not read from the vehicle file).
  bool autopilot_arms = false;
  /// Companion mode: the takeoff fails when the autopilot has not armed
  /// under offboard control this long after it was asked (the stream, the
  /// mode switch and arming with their retries: companion.arm_timeout_s).
  double arm_timeout_s = 20.0;
};

struct LandingParams {
  friend bool operator==(const LandingParams&, const LandingParams&) = default;
  double approach_altitude_m = 4.0;  ///< above home, where the pad is looked for
  double return_speed_mps = 2.0;
  double look_s = 1.0;  ///< dwell with the camera on before searching
  guidance::SpiralSearchParams search;
  double converge_timeout_s = 15.0;
  double align_height_m = 2.0;      ///< h_align above the pad (§4.1.2)
  double align_tolerance_m = 0.06;  ///< lateral error to start the descent
  double align_settle_s = 1.0;
  /// While settling: off the landing point by more than this many
  /// align_tolerance_m (or the pad estimate moved by one), after
  /// `realign_after_s`, align again.
  double realign_factor = 3.0;
  double realign_after_s = 1.0;
  double settle_timeout_s = 15.0;  ///< not settled this long: restart the approach
  double descent_speed_mps = 0.3;
  /// The descent line ends this far below the landing point, so that it does
  /// not slow before the feet touch [m].
  double descent_overshoot_m = 0.5;
  double climb_back_speed_mps = 0.6;  ///< back up to the alignment height after an abort
  double touchdown_height_m = 0.3;    ///< paper §7.5
  double touchdown_speed_mps = 0.1;   ///< paper §7.5
  /// Touchdown also needs the thrust below this fraction of hover, all held
  /// for `touchdown_hold_s` (the land detector).
  double touchdown_thrust_fraction = 0.8;
  double touchdown_hold_s = 0.5;
  double decision_height_m = 0.8;     ///< above the pad: below it, no more corrections
  double lateral_tolerance_m = 0.15;  ///< at the decision height, else abort and retry
  double decision_band_m = 0.05;      ///< "at the decision height": within this of it
  int max_approaches = 3;
  /// The descent has ended this long without a touchdown: the pad estimate
  /// it was planned on was wrong (it moved since), abort and retry.
  double touchdown_timeout_s = 5.0;
  /// The camera failing (too few frames): held in look this long, in all,
  /// for them to return before the landing fails (it lands in place).
  double camera_wait_s = 60.0;
  double pad_lost_s = 2.0;         ///< no tag for this long while on the pad: lost
  double centre_distance_m = 1.0;  ///< converging this far off the pad: move over it
};

struct EmergencyLanderParams {
  friend bool operator==(const EmergencyLanderParams&, const EmergencyLanderParams&) = default;
  double descent_speed_mps = 0.3;       ///< paper §7.6
  double touchdown_speed_mps = 0.1;     ///< paper §7.6
  double wind_descent_speed_mps = 1.5;  ///< when the position cannot be held
};

/// Holding position: the tracking error that says the vehicle cannot (a
/// wind beyond its limit, a failing motor).
struct PositionHoldParams {
  friend bool operator==(const PositionHoldParams&, const PositionHoldParams&) = default;
  double max_error_m = 4.0;    ///< horizontal, reference to estimate
  double time_s = 6.0;         ///< beyond it this long ...
  double closing_mps = 0.5;    ///< ... closing in on the reference slower: position_not_held
  double closing_tau_s = 0.5;  ///< the closing rate's low-pass (short: a gust's end shows soon)
  double far_error_m = 25.0;   ///< this far off and moving away: position_not_held at once
};

struct BatteryPolicyParams {
  friend bool operator==(const BatteryPolicyParams&, const BatteryPolicyParams&) = default;
  double capacity_ah = 6.2;  ///< from the vehicle's battery section
  int cells = 3;
  std::vector<double> ocv_per_cell;  ///< soc, volts pairs (the battery section's table)
  // The pack's Thevenin model (battery section): R0 in series, R1 || C1.
  double series_resistance_ohm = 0.03;
  double polarization_resistance_ohm = 0.015;
  double polarization_time_constant_s = 30.0;
  double reserve_fraction = 0.15;    ///< of the capacity, kept after landing
  double critical_fraction = 0.08;   ///< below: land now
  double critical_v_per_cell = 3.7;  ///< load-compensated cell voltage below: land now
  double search_allowance_s = 90.0;
  double landing_allowance_s = 60.0;
  double takeoff_soc = 0.95;      ///< charge level to fly again (checked before every takeoff)
  double report_timeout_s = 2.0;  ///< at boot, for the first battery report before deciding
};

struct ChargingParams {
  friend bool operator==(const ChargingParams&, const ChargingParams&) = default;
  double contact_timeout_s = 10.0;  ///< after touchdown, for the charger to report current
  double min_current_a = 0.5;
  int max_retries = 3;  ///< re-landings on a pad that gives no current
  double hop_height_m = 1.5;
};

struct AutonomyParams {
  friend bool operator==(const AutonomyParams&, const AutonomyParams&) = default;
  TakeoffParams takeoff;
  LandingParams landing;
  EmergencyLanderParams emergency;
  PositionHoldParams hold;
  BatteryPolicyParams battery;
  ChargingParams charging;
  double state_lost_s = 0.25;  ///< invalid estimate this long in the air: lost
  /// The camera on for camera_grace_s and delivering fewer frames a second
  /// than this: failing.
  double min_camera_rate_hz = 3.0;
  double camera_grace_s = 2.0;
  /// A rotor slower than this while armed, for motor_rpm_low_s, has failed.
  double min_armed_rpm = 500.0;
  double motor_rpm_low_s = 0.5;
  /// After a geofence breach, the estimate must be back inside the fence
  /// this long before another breach is an event of its own [s].
  double geofence_rearm_s = 2.0;
  int storage_max_events = 20000;  ///< the storage's event log keeps this many (bounded file)

  /// Reads the vehicle file's `autonomy` section (finished) and the battery
  /// capacity and cell count from `battery`.
  [[nodiscard]] static AutonomyParams read(const params::Reader& root);
};

}  // namespace aerie::autonomy
