#pragma once

#include "aerie/control/control_params.hpp"
#include "aerie/core/params.hpp"

namespace aerie::control::testing {

inline ControlParams default_params() {
  return ControlParams::read(
      params::Reader::from_file(std::string(AERIE_SOURCE_DIR) + "/config/vehicles/pelican.yaml"),
      9.80665);
}

}  // namespace aerie::control::testing
