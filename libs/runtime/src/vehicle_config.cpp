#include "aerie/runtime/vehicle_config.hpp"

#include <filesystem>

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/spiral_search.hpp"

namespace aerie::runtime {

Result<VehicleConfig> load_vehicle_config(const std::string& path) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  return params::load<VehicleConfig>(path, [&](params::Reader& r) {
    VehicleConfig v;
    v.name = r.text("name");
    v.limits = guidance::VehicleLimits::read(r.section("limits"));
    v.planner = guidance::PlannerParams::read(r.section("guidance"), v.limits);
    v.sim = sim::SimVehicle::read(r);
    v.control = control::ControlParams::read(r, geometry::kGravity);
    v.estimator = estimation::EstimatorParams::read(r, geometry::kGravity);
    v.autonomy = autonomy::AutonomyParams::read(r);
    v.vision = vision::LandingVisionParams::read(r.section("vision"));
    if (auto p = r.optional_section("payload")) v.payload = PayloadParams::read(*p);
    if (auto c = r.optional_section("companion")) {
      v.companion = companion::CompanionParams::read(*c);
      v.autonomy.takeoff.arm_timeout_s = v.companion->arm_timeout_s;
    }
    // The spiral search is planned only when the pad is not found, maybe
    // weeks into a deployment: a search that cannot be planned is refused here.
    if (auto s = guidance::build_spiral_search(Eigen::Vector3d::Zero(), 0.0,
                                               v.autonomy.landing.search, v.limits, v.planner);
        !s) {
      r.section("autonomy")
          .section("landing")
          .fail("search", "the spiral search cannot be planned within the vehicle's limits (" +
                              s.error().message + ")");
    }
    // The motor check expects the controller's idle speed.
    v.autonomy.takeoff.nominal_rpm = v.control.min_rotor_speed_radps * 60.0 / (2.0 * geometry::kPi);
    const std::string cam_path = std::filesystem::path(v.sim.camera_file).is_absolute()
                                     ? v.sim.camera_file
                                     : (dir / v.sim.camera_file).lexically_normal().string();
    auto cam = vision::load_camera_file(cam_path, v.sim.camera_id);
    if (!cam) r.section("camera").fail("file", cam.error().message);
    v.camera = *cam;
    r.finish();
    return v;
  });
}

guidance::MissionContext mission_context(const sim::Scenario& scenario,
                                         const VehicleConfig& vehicle) {
  guidance::MissionContext c;
  c.origin =
      guidance::GeoPoint{scenario.origin.lat_deg, scenario.origin.lon_deg, scenario.origin.alt_m};
  c.max_speed_mps = vehicle.limits.max_speed_mps;
  return c;
}

}  // namespace aerie::runtime
