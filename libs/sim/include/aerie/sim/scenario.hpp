#pragma once
/// A scenario YAML (config/scenarios/*.yaml) names everything a simulated run
/// needs besides the stack: vehicle and mission files, seed, where the world
/// is, the landing pad, wind, sensor noise scales and a fault timeline. See
/// docs/scenario-file.md for every key.
///
/// Relative paths are resolved against the directory of the scenario file;
/// paths given with `--set` against the current directory.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/core/result.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/sim/faults.hpp"
#include "aerie/sim/wind.hpp"

namespace aerie::sim {

struct Geodetic {
  double lat_deg = 34.2013;  ///< default: Pasadena, CA (the paper's JPL)
  double lon_deg = -118.1714;
  double alt_m = 350.0;
};

struct MagneticField {
  double declination_rad = 0.2025;  ///< east of true north
  double inclination_rad = 1.03;    ///< below the horizontal
  double strength_ut = 47.0;
  /// The field vector in W (ENU) [uT].
  [[nodiscard]] Eigen::Vector3d field_W() const;
};

struct PadParams {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double size_m = 0.9;            ///< side of the square charging surface
  double dust_probability = 0.0;  ///< chance that a landing makes no electrical contact

  /// True when a world point lies on the charging surface.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p_W) const;
};

/// What the landing station's operator does (paper §3: a mission plan, the
/// start command, the mission-end command), scripted at simulated times.
enum class OperatorActionKind { kUploadMission, kStart, kEnd, kPause, kResume };

struct OperatorAction {
  double at_s = 0.0;
  OperatorActionKind kind = OperatorActionKind::kEnd;
  std::string mission_path;  ///< an upload's file, as resolved
  std::string mission_text;  ///< its text, read when the scenario is loaded
};

/// What the vehicle's controllers and its landing fly on (`navigation`):
/// its own EKF and the landing vision's pad estimate, or the simulator's true
/// state and the true pad pose, as the paper's SITL study did (§8.1).
enum class Navigation { kEkf, kTruth };
[[nodiscard]] const char* to_string(Navigation n);

struct Scenario {
  std::string name;
  uint64_t seed = 1;
  std::string vehicle_path;
  std::string mission_path;
  std::optional<Duration> duration;
  Geodetic origin;
  MagneticField magnetic_field;
  PadParams pad;
  double initial_soc = 1.0;
  Navigation navigation = Navigation::kEkf;
  WindParams wind;
  double imu_noise_scale = 1.0;
  double gps_noise_scale = 1.0;
  double baro_noise_scale = 1.0;
  double mag_noise_scale = 1.0;
  std::vector<Fault> faults;
  std::string bundle_path;         ///< the landing station's tag bundle
  double illumination = 1.0;       ///< daylight scale (1 = full sun)
  double illumination_walk = 0.0;  ///< log-illumination random walk [1/sqrt(s)] (clouds)
  /// The landing station's WiFi link, up while the vehicle rests on the pad
  /// (paper §3): its throughput [Mbit/s] (`link.mbps`).
  double link_mbps = 20.0;
  /// The onboard capture store's size in this scenario [bytes]
  /// (`payload.store_quota_mb`: a smaller card than the vehicle file's).
  std::optional<int64_t> payload_store_quota_bytes;
  /// The operator's timeline (`operator:`), in time order.
  std::vector<OperatorAction> operator_actions;
  /// The scenario as YAML after overrides (the effective configuration).
  std::string effective_yaml;
};

/// The top-level keys that name a file: relative to the scenario's folder
/// when written in the file, taken as given (relative to the working
/// directory) when they come from an override.
inline constexpr std::array<std::string_view, 3> kScenarioFileKeys = {"vehicle", "mission",
                                                                      "bundle"};

/// Loads a scenario file and applies `KEY=VALUE` overrides, all strictly.
[[nodiscard]] Result<Scenario> load_scenario(const std::string& path,
                                             const std::vector<std::string>& overrides = {});

}  // namespace aerie::sim
