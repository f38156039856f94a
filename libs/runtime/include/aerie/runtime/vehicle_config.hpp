#pragma once
/// The vehicle YAML (`config/vehicles/*.yaml`): one file per airframe, one
/// section per subsystem that needs it. Each subsystem reads its own section;
/// this is the one place that knows the file's layout.

#include <optional>
#include <string>

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/companion/companion_params.hpp"
#include "aerie/control/control_params.hpp"
#include "aerie/core/result.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/payload_recorder.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/sim/simulator.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/landing_vision.hpp"

namespace aerie::runtime {

struct VehicleConfig {
  std::string name;
  guidance::VehicleLimits limits;
  guidance::PlannerParams planner;
  control::ControlParams control;
  estimation::EstimatorParams estimator;
  sim::SimVehicle sim;                 ///< the physical model the simulator flies
  vision::CameraConfig camera;         ///< the navigation camera (`camera.file`)
  vision::LandingVisionParams vision;  ///< the landing vision's settings (`vision`)
  autonomy::AutonomyParams autonomy;
  /// The thermal payload and its onboard store (`payload`; absent: none).
  std::optional<PayloadParams> payload;
  /// How `aerie vehicle` flies beside an autopilot (`companion`; absent: the
  /// vehicle flies the full stack only).
  std::optional<companion::CompanionParams> companion;
};

[[nodiscard]] Result<VehicleConfig> load_vehicle_config(const std::string& path);

/// What a mission file flown in `scenario` by `vehicle` is read against: the
/// scenario's origin (geodetic waypoints, plans) and the vehicle's speed limit.
[[nodiscard]] guidance::MissionContext mission_context(const sim::Scenario& scenario,
                                                       const VehicleConfig& vehicle);

}  // namespace aerie::runtime
