#include "fuzz_targets.hpp"

namespace aerie::fuzz {

const std::vector<NamedTarget>& targets() {
  static const std::vector<NamedTarget> all = {
      {"mission", mission},
      {"plan", plan},
      {"vehicle", vehicle},
      {"scenario", scenario},
      {"camera", camera},
      {"bundle", bundle},
      {"fault_matrix", fault_matrix},
      {"overrides", overrides},
      {"inertialnav", inertialnav},
      {"image", image},
      {"station_request", station_request},
      {"capture_png", capture_png},
      {"mavlink", mavlink},
      {"camera_channel", camera_channel},
      {"autopilot_link", autopilot_link},
      {"campaign", campaign},
      {"recording", recording},
  };
  return all;
}

}  // namespace aerie::fuzz
