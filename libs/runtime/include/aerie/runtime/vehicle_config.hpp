#pragma once
/// The vehicle YAML (`config/vehicles/*.yaml`): one file per airframe, one
/// section per subsystem that needs it. Each subsystem reads its own section;
/// this is the one place that knows the file's layout.

#include <optional>
#include <string>

#include "aerie/autonomy/autonomy_params.hpp"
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
  sim::SimVehicle sim;          ///< the physical model the simulator flies
  vision::CameraConfig camera;  ///< the navigation camera (`camera.file`)
  /// The landing vision's settings (not yet in the vehicle file).
  vision::LandingVisionParams vision = flight_vision_params();
  autonomy::AutonomyParams autonomy;
  /// The thermal payload and its onboard store (`payload`; absent: none).
  std::optional<PayloadParams> payload;

  /// What the flight stack runs: quad detection on the image decimated by 2,
  /// 2.5x faster than full resolution, the corners still refined on the
  /// full image; accuracy is unchanged up to 7 m and the bundle is still
  /// found from 10 m (docs/autonomy.md) -- the landing flies at 2-6 m.
  [[nodiscard]] static vision::LandingVisionParams flight_vision_params() {
    vision::LandingVisionParams p;
    p.detector.quad_decimate = 2.0f;
    return p;
  }
};

[[nodiscard]] Result<VehicleConfig> load_vehicle_config(const std::string& path);

/// What a mission file flown in `scenario` by `vehicle` is read against: the
/// scenario's origin (geodetic waypoints, plans) and the vehicle's speed limit.
[[nodiscard]] guidance::MissionContext mission_context(const sim::Scenario& scenario,
                                                       const VehicleConfig& vehicle);

}  // namespace aerie::runtime
