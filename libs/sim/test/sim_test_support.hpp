#pragma once
// Fixtures shared by the simulator tests: the default vehicle and scenario.

#include <string>

#include "aerie/core/params.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/sim/simulator.hpp"

namespace aerie::sim::testing {

inline std::string config(const std::string& rel) {
  return std::string(AERIE_SOURCE_DIR) + "/config/" + rel;
}

inline SimVehicle default_vehicle() {
  return SimVehicle::read(params::Reader::from_file(config("vehicles/pelican.yaml")));
}

inline Scenario default_scenario(const std::vector<std::string>& overrides = {}) {
  return load_scenario(config("scenarios/default.yaml"), overrides).value();
}

}  // namespace aerie::sim::testing
