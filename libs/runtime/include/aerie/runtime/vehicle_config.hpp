#pragma once
/// The vehicle YAML (`config/vehicles/*.yaml`): one file per airframe, one
/// section per subsystem that needs it. Each subsystem reads its own section;
/// this is the one place that knows the file's layout.

#include <string>

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/control/control_params.hpp"
#include "aerie/core/result.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/sim/simulator.hpp"
#include "aerie/vision/camera_file.hpp"

namespace aerie::runtime {

struct VehicleConfig {
  std::string name;
  guidance::VehicleLimits limits;
  guidance::PlannerParams planner;
  control::ControlParams control;
  estimation::EstimatorParams estimator;
  sim::SimVehicle sim;          ///< the physical model the simulator flies
  vision::CameraConfig camera;  ///< the navigation camera (`camera.file`)
  autonomy::AutonomyParams autonomy;
};

[[nodiscard]] Result<VehicleConfig> load_vehicle_config(const std::string& path);

}  // namespace aerie::runtime
