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

autonomy::EngineConfig engine_config_for(const VehicleConfig& vehicle,
                                         const sim::Scenario& scenario,
                                         const guidance::MissionSpec& mission,
                                         guidance::Trajectory planned, const estimation::Site& site,
                                         int max_flights) {
  autonomy::EngineConfig c;
  c.params = vehicle.autonomy;
  c.planner = {vehicle.limits, vehicle.planner};
  c.mission = std::make_shared<const guidance::Trajectory>(std::move(planned));
  c.cyclic = mission.repeat == guidance::Repeat::kCyclic;
  if (!mission.geofence.empty())
    c.geofence = std::make_shared<const guidance::Geofence>(mission.geofence);
  c.mission_name = mission.name;
  // The station as surveyed: B at rest on the pad centre, the landing point.
  c.surveyed_home_p_WB = *site.home_p_WB;
  c.surveyed_pad = {Eigen::Vector3d(scenario.pad.x_m, scenario.pad.y_m, 0.0), scenario.pad.yaw_rad};
  c.rest_height_m = site.home_p_WB->z();  // the pad surface is W's z = 0
  c.q_BC = vehicle.camera.T_BC.q;
  c.max_flights = max_flights;
  return c;
}

}  // namespace aerie::runtime
