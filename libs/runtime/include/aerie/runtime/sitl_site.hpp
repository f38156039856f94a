#pragma once
/// What the onboard software of a simulated vehicle is told, as a real one
/// is told at its installation: the site it flies from, and estimator
/// settings that suit the simulated sensors; and the autonomy engine's
/// configuration for the vehicle, the site and the mission.

#include "aerie/autonomy/engine.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/sim/vehicle_model.hpp"

namespace aerie::runtime {

/// The scenario's datum and field, and where B rests on the (surveyed) pad.
[[nodiscard]] estimation::Site site_of(const sim::Scenario& scenario,
                                       const sim::VehicleModel& model);

/// The vehicle file's estimator settings for the scenario's sensors. A
/// noise-free simulated IMU (`imu.noise_scale: 0`) repeats its output exactly
/// while the vehicle rests, which the stuck-IMU test rightly takes for a
/// failed sensor -- and the vehicle would never take off. For such an IMU the
/// test means nothing, so it is switched off.
[[nodiscard]] estimation::EstimatorParams estimator_params_for(const sim::Scenario& scenario,
                                                               estimation::EstimatorParams p);

/// The engine's configuration for `vehicle` flying `mission` (planned as
/// `planned`) from the scenario's site: its surveyed pad and home.
[[nodiscard]] autonomy::EngineConfig engine_config_for(const VehicleConfig& vehicle,
                                                       const sim::Scenario& scenario,
                                                       const guidance::MissionSpec& mission,
                                                       guidance::Trajectory planned,
                                                       const estimation::Site& site,
                                                       int max_flights);

}  // namespace aerie::runtime
