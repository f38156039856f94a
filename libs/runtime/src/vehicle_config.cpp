#include "aerie/runtime/vehicle_config.hpp"

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::runtime {

Result<VehicleConfig> load_vehicle_config(const std::string& path) {
  return params::load<VehicleConfig>(path, [](params::Reader& r) {
    VehicleConfig v;
    v.name = r.text("name");
    v.limits = guidance::VehicleLimits::read(r.section("limits"));
    v.planner = guidance::PlannerParams::read(r.section("guidance"), v.limits);
    v.sim = sim::SimVehicle::read(r);
    v.control = control::ControlParams::read(r, geometry::kGravity);
    r.finish();
    return v;
  });
}

}  // namespace aerie::runtime
