// Fuzz targets of the YAML configuration formats. Each writes its input where
// the real file would be and calls the same loader the program calls; a
// loaded mission is also planned, as `aerie mission check` would.
#include <algorithm>
#include <string>

#include "aerie/campaign/campaign_file.hpp"
#include "aerie/campaign/plan.hpp"
#include "aerie/campaign/run_results.hpp"
#include "aerie/core/duration_text.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/qgc_plan.hpp"
#include "aerie/runtime/fault_matrix.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "fuzz_targets.hpp"
#include "scratch.hpp"

namespace aerie::fuzz {
namespace {

const runtime::VehicleConfig& pelican() {
  static const runtime::VehicleConfig v =
      runtime::load_vehicle_config(config_file("vehicles/pelican.yaml")).value();
  return v;
}

}  // namespace

void mission(const uint8_t* data, size_t size) {
  const auto spec =
      guidance::load_mission_file(write_input("missions", "fuzz-input.yaml", data, size));
  if (!spec) return;
  const auto traj = guidance::build_mission_trajectory(*spec, pelican().limits, pelican().planner);
  if (!traj) return;
  // A bounded number of samples: the planner's output must be finite everywhere.
  const double T = traj->duration();
  for (int i = 0; i <= 64; ++i) {
    const auto p = traj->sample(T * i / 64.0);
    if (!p.p_WB.allFinite() || !p.v_WB.allFinite()) __builtin_trap();
  }
}

void plan(const uint8_t* data, size_t size) {
  // Read both ways: around the plan's own home, and around a station origin.
  const std::string text(reinterpret_cast<const char*>(data), size);
  guidance::MissionContext around_home;
  around_home.max_speed_mps = pelican().limits.max_speed_mps;
  guidance::MissionContext around_station = around_home;
  around_station.origin = guidance::GeoPoint{34.2013, -118.1714, 350.0};
  for (const auto& context : {around_home, around_station}) {
    const auto spec = guidance::import_plan_text(text, "fuzz-input.plan", context);
    if (!spec) continue;
    const auto traj =
        guidance::build_mission_trajectory(*spec, pelican().limits, pelican().planner);
    if (!traj) continue;
    const double T = traj->duration();
    for (int i = 0; i <= 64; ++i) {
      if (!traj->sample(T * i / 64.0).p_WB.allFinite()) __builtin_trap();
    }
    // What the import accepted, exported and read back, plans again.
    const auto back = guidance::import_plan_text(
        guidance::export_plan(*spec, context.origin.value_or(guidance::GeoPoint{34.2, -118.2, 0})),
        "fuzz-export.plan", context);
    if (!back) __builtin_trap();
  }
}

void vehicle(const uint8_t* data, size_t size) {
  (void)runtime::load_vehicle_config(write_input("vehicles", "fuzz-input.yaml", data, size));
}

void scenario(const uint8_t* data, size_t size) {
  (void)sim::load_scenario(write_input("scenarios", "fuzz-input.yaml", data, size));
}

void camera(const uint8_t* data, size_t size) {
  const std::string path = write_input("cameras", "fuzz-input.yaml", data, size);
  (void)vision::load_camera_file(path, "cam0");
  (void)vision::load_camera_file(path, "cam1");
}

void bundle(const uint8_t* data, size_t size) {
  (void)vision::load_bundle_file(write_input("bundles", "fuzz-input.yaml", data, size));
}

void fault_matrix(const uint8_t* data, size_t size) {
  // The matrix names its base scenario relative to itself, as config/ does.
  (void)runtime::load_fault_matrix(write_input("", "fuzz-matrix.yaml", data, size));
}

void overrides(const uint8_t* data, size_t size) {
  // First line: a duration as `--duration` takes it; every further line one
  // `--set KEY=VALUE`, applied to the default scenario.
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t eol = std::min(text.find('\n'), text.size());
  (void)parse_duration(std::string_view(text).substr(0, eol));
  std::vector<std::string> sets;
  for (size_t at = eol + 1; at < text.size() && sets.size() < 16;) {
    const size_t end = std::min(text.find('\n', at), text.size());
    sets.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  (void)sim::load_scenario(config_file("scenarios/default.yaml"), sets);
}

void campaign(const uint8_t* data, size_t size) {
  // A campaign file beside config/campaigns/'s, then its plan and (for a
  // small one) every cell's scenario, as aerie campaign does before a run.
  const auto c = campaign::load_campaign(write_input("campaigns", "fuzz-input.yaml", data, size));
  if (c && c->cell_count() * c->seeds.count() <= 64) {
    const auto p = campaign::make_plan(*c);
    if (p.runs.size() != c->cell_count() * c->seeds.count()) __builtin_trap();
    if (c->cell_count() <= 4) (void)campaign::check_cells(*c, p);
  }
  // The same bytes as a run's CSV file read back (flights.csv, battery.csv).
  (void)campaign::parse_csv(std::string_view(reinterpret_cast<const char*>(data), size),
                            "fuzz.csv");
}

}  // namespace aerie::fuzz
