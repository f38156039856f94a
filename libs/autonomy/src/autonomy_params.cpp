#include "aerie/autonomy/autonomy_params.hpp"

namespace aerie::autonomy {

using params::Bounds;

AutonomyParams AutonomyParams::read(const params::Reader& root) {
  AutonomyParams p;
  {
    const params::Reader b = root.section("battery");
    p.battery.capacity_ah = b.number("capacity_ah", Bounds::positive());
    p.battery.cells = static_cast<int>(b.integer("cells", Bounds::closed(1, 14)));
    p.battery.ocv_per_cell = b.number_list("ocv_per_cell", 4);
    p.battery.series_resistance_ohm = b.number("series_resistance_ohm", Bounds::non_negative());
    p.battery.polarization_resistance_ohm =
        b.number("polarization_resistance_ohm", Bounds::non_negative());
    p.battery.polarization_time_constant_s =
        b.number("polarization_time_constant_s", Bounds::positive());
  }
  const params::Reader a = root.section("autonomy");
  {
    const params::Reader t = a.section("takeoff");
    p.takeoff.spin_s = t.number("motor_check_spin_s", Bounds::positive());
    p.takeoff.tolerance_rpm = t.number("motor_check_tolerance_rpm", Bounds::positive());
    p.takeoff.attempts =
        static_cast<int>(t.integer("motor_check_attempts", Bounds::closed(1, 100)));
    p.takeoff.settle_s = t.number("settle_s", Bounds::closed(0, 60));
    p.takeoff.estimator_timeout_s = t.number("estimator_timeout_s", Bounds::positive());
    p.takeoff.estimator_attempts =
        static_cast<int>(t.integer("estimator_attempts", Bounds::closed(1, 100)));
    p.takeoff.estimator_pause_s = t.number("estimator_pause_s", Bounds::non_negative());
    p.takeoff.altitude_m = t.number("altitude_m", Bounds::positive());
    p.takeoff.climb_speed_mps = t.number("climb_speed_mps", Bounds::positive());
    p.takeoff.retry_backoff_s = t.number("retry_backoff_s", Bounds::closed(1, 86400));
    p.takeoff.retry_backoff_max_s =
        t.number("retry_backoff_max_s", Bounds::closed(p.takeoff.retry_backoff_s, 86400));
    p.takeoff.max_aborted_takeoffs =
        static_cast<int>(t.integer("max_aborted_takeoffs", Bounds::closed(1, 1000)));
    t.finish();
  }
  {
    const params::Reader l = a.section("landing");
    auto& L = p.landing;
    L.approach_altitude_m = l.number("approach_altitude_m", Bounds::positive());
    L.return_speed_mps = l.number("return_speed_mps", Bounds::positive());
    L.look_s = l.number("look_s", Bounds::non_negative());
    {
      const params::Reader s = l.section("search");
      L.search.altitude_m = s.number("altitude_m", Bounds::positive());
      L.search.overlap = s.number("overlap", Bounds::closed(0.0, 0.9));
      L.search.max_radius_m = s.number("max_radius_m", Bounds::positive());
      L.search.speed_mps = s.number("speed_mps", Bounds::positive());
      s.finish();
    }
    L.converge_timeout_s = l.number("converge_timeout_s", Bounds::positive());
    L.align_height_m = l.number("align_height_m", Bounds::positive());
    L.align_tolerance_m = l.number("align_tolerance_m", Bounds::positive());
    L.align_settle_s = l.number("align_settle_s", Bounds::non_negative());
    L.realign_factor = l.number("realign_factor", Bounds::closed(1, 100));
    L.realign_after_s = l.number("realign_after_s", Bounds::non_negative());
    L.settle_timeout_s = l.number("settle_timeout_s", Bounds::positive());
    L.descent_speed_mps = l.number("descent_speed_mps", Bounds::positive());
    L.descent_overshoot_m = l.number("descent_overshoot_m", Bounds::closed(0, 5));
    L.climb_back_speed_mps = l.number("climb_back_speed_mps", Bounds::positive());
    L.touchdown_height_m = l.number("touchdown_height_m", Bounds::positive());
    L.touchdown_speed_mps = l.number("touchdown_speed_mps", Bounds::positive());
    L.touchdown_thrust_fraction = l.number("touchdown_thrust_fraction", Bounds::open_closed(0, 1));
    L.touchdown_hold_s = l.number("touchdown_hold_s", Bounds::positive());
    L.decision_height_m = l.number("decision_height_m", Bounds::positive());
    L.lateral_tolerance_m = l.number("lateral_tolerance_m", Bounds::positive());
    L.decision_band_m = l.number("decision_band_m", Bounds::positive());
    L.max_approaches = static_cast<int>(l.integer("max_approaches", Bounds::closed(1, 20)));
    L.touchdown_timeout_s = l.number("touchdown_timeout_s", Bounds::positive());
    L.camera_wait_s = l.number("camera_wait_s", Bounds::non_negative());
    L.pad_lost_s = l.number("pad_lost_s", Bounds::positive());
    L.centre_distance_m = l.number("centre_distance_m", Bounds::positive());
    l.finish();
    if (L.decision_height_m >= L.align_height_m) {
      l.fail("decision_height_m",
             "must be below align_height_m (" + std::to_string(L.align_height_m) + ")");
    }
  }
  {
    const params::Reader e = a.section("emergency_lander");
    p.emergency.descent_speed_mps = e.number("descent_speed_mps", Bounds::positive());
    p.emergency.touchdown_speed_mps = e.number("touchdown_speed_mps", Bounds::positive());
    p.emergency.wind_descent_speed_mps =
        e.number("wind_descent_speed_mps", Bounds::closed(0.1, 2.5));
    e.finish();
  }
  {
    const params::Reader b = a.section("battery_policy");
    auto& B = p.battery;
    B.reserve_fraction = b.number("reserve_fraction", Bounds::closed(0.0, 0.9));
    B.critical_fraction = b.number("critical_fraction", Bounds::closed(0.0, 0.9));
    B.critical_v_per_cell = b.number("critical_v_per_cell", Bounds::positive());
    B.search_allowance_s = b.number("search_allowance_s", Bounds::non_negative());
    B.landing_allowance_s = b.number("landing_allowance_s", Bounds::non_negative());
    B.takeoff_soc = b.number("takeoff_soc", Bounds::closed(0.1, 1.0));
    B.report_timeout_s = b.number("report_timeout_s", Bounds::closed(0.1, 60));
    b.finish();
    if (B.critical_fraction >= B.reserve_fraction) {
      b.fail("critical_fraction", "must be below reserve_fraction");
    }
  }
  {
    const params::Reader c = a.section("charging");
    p.charging.contact_timeout_s = c.number("contact_timeout_s", Bounds::positive());
    p.charging.min_current_a = c.number("min_current_a", Bounds::positive());
    p.charging.max_retries = static_cast<int>(c.integer("max_retries", Bounds::closed(0, 20)));
    p.charging.hop_height_m = c.number("hop_height_m", Bounds::positive());
    c.finish();
  }
  p.state_lost_s = a.number("state_lost_s", Bounds::positive());
  p.min_camera_rate_hz = a.number("min_camera_rate_hz", Bounds::closed(0.1, 1000.0));
  p.camera_grace_s = a.number("camera_grace_s", Bounds::closed(0.0, 60.0));
  p.min_armed_rpm = a.number("min_armed_rpm", Bounds::closed(0.0, 100000.0));
  p.motor_rpm_low_s = a.number("motor_rpm_low_s", Bounds::closed(0.0, 60.0));
  p.geofence_rearm_s = a.number("geofence_rearm_s", Bounds::closed(0.0, 600.0));
  {
    const params::Reader h = a.section("position_hold");
    p.hold.max_error_m = h.number("max_error_m", Bounds::positive());
    p.hold.time_s = h.number("time_s", Bounds::positive());
    p.hold.closing_mps = h.number("closing_mps", Bounds::non_negative());
    p.hold.closing_tau_s = h.number("closing_tau_s", Bounds::closed(0.05, 10.0));
    p.hold.far_error_m = h.number("far_error_m", Bounds::positive());
    if (p.hold.far_error_m <= p.hold.max_error_m) {
      h.fail("far_error_m", "expected more than max_error_m");
    }
    h.finish();
  }
  p.storage_max_events =
      static_cast<int>(a.integer("storage_max_events", Bounds::closed(100, 10000000)));
  a.finish();
  return p;
}

}  // namespace aerie::autonomy
