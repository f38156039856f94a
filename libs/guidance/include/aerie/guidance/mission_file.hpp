#pragma once
/// The mission YAML (documented in docs/mission-file.md):
///
///   name: field-survey
///   cruise_speed_mps: 2.0
///   repeat: once            # once | cyclic
///   corner_tolerance_m: 1.0 # optional
///   yaw_deg: 0              # optional, heading held during the mission
///   waypoints:              # local ENU metres relative to home
///     - {p: [0, 0, 10], hover_s: 5}
///     - {p: [20, 0, 10], speed_mps: 1.5}   # speed of the segment leaving it

#include <string>

#include "aerie/core/params.hpp"
#include "aerie/guidance/mission.hpp"

namespace aerie::guidance {

/// Reads and structurally validates a mission map; throws params::ConfigError
/// naming the file, line and key.
[[nodiscard]] MissionSpec read_mission(const params::Reader& r);

/// Loads a mission file.
[[nodiscard]] Result<MissionSpec> load_mission_file(const std::string& path);
/// The same from the text of a mission file (an upload to the landing
/// station); `source_name` stands in for the file's name in messages.
[[nodiscard]] Result<MissionSpec> load_mission_text(const std::string& text,
                                                    const std::string& source_name);

}  // namespace aerie::guidance
