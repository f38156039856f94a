#include "aerie/runtime/sitl_site.hpp"

#include "aerie/sim/simulator.hpp"

namespace aerie::runtime {

estimation::Site site_of(const sim::Scenario& scenario, const sim::VehicleModel& model) {
  estimation::Site s;
  s.home_p_WB = sim::Simulator::resting_on_pad(model, scenario.pad, 9.80665).p_WB;
  s.lat_deg = scenario.origin.lat_deg;
  s.lon_deg = scenario.origin.lon_deg;
  s.alt_m = scenario.origin.alt_m;
  s.field_W_ut = scenario.magnetic_field.field_W();
  return s;
}

estimation::EstimatorParams estimator_params_for(const sim::Scenario& scenario,
                                                 estimation::EstimatorParams p) {
  if (scenario.imu_noise_scale == 0.0) p.stuck_samples = 0;
  return p;
}

}  // namespace aerie::runtime
