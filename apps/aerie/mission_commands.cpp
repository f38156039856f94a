#include "mission_commands.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/qgc_plan.hpp"
#include "aerie/guidance/transfer.hpp"
#include "aerie/runtime/mission_check.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"
#include "cli_support.hpp"

namespace aerie::cli {
namespace {

struct MissionOptions {
  std::string mission;
  std::string vehicle;
  bool json = false;
  double rate_hz = 20.0;
  std::string out;
  std::vector<double> origin;  // --origin LAT,LON,ALT
  std::string scenario;        // --scenario: its origin
  std::string format = "plan";
};

// The station origin that geodetic waypoints and plans are converted around:
// --origin, or the scenario's; none if neither is given.
std::optional<guidance::GeoPoint> station_origin(const MissionOptions& o) {
  if (!o.origin.empty() && !o.scenario.empty()) {
    throw CommandError("--origin and --scenario both give the station origin; give one");
  }
  if (!o.origin.empty()) {
    const guidance::GeoPoint g{o.origin[0], o.origin[1], o.origin[2]};
    if (!(std::abs(g.lat_deg) <= 90.0 && std::abs(g.lon_deg) <= 180.0 && g.alt_m >= -500.0 &&
          g.alt_m <= 9000.0)) {
      throw CommandError(
          "--origin: expected a latitude in [-90, 90], a longitude in [-180, 180] and an "
          "altitude in [-500, 9000] m");
    }
    return g;
  }
  if (o.scenario.empty()) return std::nullopt;
  auto scenario = sim::load_scenario(o.scenario, {});
  if (!scenario) throw CommandError(scenario.error().message);
  return guidance::GeoPoint{scenario->origin.lat_deg, scenario->origin.lon_deg,
                            scenario->origin.alt_m};
}

runtime::VehicleConfig vehicle_of(const MissionOptions& o) {
  const std::string vehicle_path =
      o.vehicle.empty() ? config_path("vehicles/pelican.yaml") : o.vehicle;
  auto vehicle = runtime::load_vehicle_config(vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  return std::move(vehicle).value();
}

guidance::MissionSpec load(const MissionOptions& o, const runtime::VehicleConfig& vehicle) {
  guidance::MissionContext context;
  context.origin = station_origin(o);
  context.max_speed_mps = vehicle.limits.max_speed_mps;
  auto spec = guidance::load_mission_file(o.mission, context);
  if (!spec) throw CommandError(spec.error().message);
  return std::move(spec).value();
}

runtime::CheckedMission plan(const MissionOptions& o) {
  const runtime::VehicleConfig vehicle = vehicle_of(o);
  auto m = runtime::check_mission(load(o, vehicle), vehicle);
  if (!m) throw CommandError(m.error().message);
  return std::move(m).value();
}

void print_notes(const guidance::MissionSpec& m) {
  for (const std::string& note : m.notes) std::printf("  note: %s\n", note.c_str());
}

// The waypoints where the planner lowered the speed, as JSON.
nlohmann::json slowed_json(const runtime::CheckedMission& m) {
  nlohmann::json list = nlohmann::json::array();
  for (const guidance::SlowedWaypoint& w : m.slowed) {
    list.push_back({{"waypoint", w.waypoint},
                    {"line", m.spec.waypoints[static_cast<size_t>(w.waypoint)].line},
                    {"reason", guidance::to_string(w.reason)},
                    {"from_mps", w.from_mps},
                    {"to_mps", w.to_mps}});
  }
  return list;
}

// The same as text: one line per waypoint.
void print_slowed(const runtime::CheckedMission& m) {
  if (m.slowed.empty()) {
    std::printf("  every corner, start and stop fits at the commanded speeds\n");
    return;
  }
  std::printf("  speed lowered at %zu waypoint%s:\n", m.slowed.size(),
              m.slowed.size() == 1 ? "" : "s");
  for (const guidance::SlowedWaypoint& w : m.slowed) {
    const int line = m.spec.waypoints[static_cast<size_t>(w.waypoint)].line;
    const std::string where = "waypoints[" + std::to_string(w.waypoint) + "]" +
                              (line > 0 ? " (line " + std::to_string(line) + ")" : "");
    std::printf("    %-22s %-13s %5.2f -> %5.2f m/s\n", where.c_str(),
                guidance::to_string(w.reason), w.from_mps, w.to_mps);
  }
}

void run_check(const MissionOptions& o) {
  const runtime::CheckedMission m = plan(o);
  const guidance::TrajectoryStats& s = m.stats;
  const double tilt_deg = geometry::rad_to_deg(s.max_tilt_rad);
  if (o.json) {
    nlohmann::json j = {{"duration_s", s.duration_s},       {"length_m", s.length_m},
                        {"max_speed_mps", s.max_speed_mps}, {"max_accel_mps2", s.max_accel_mps2},
                        {"max_tilt_deg", tilt_deg},         {"waypoints", m.spec.waypoints.size()},
                        {"slowed", slowed_json(m)},         {"notes", m.spec.notes}};
    std::cout << j.dump() << "\n";
    return;
  }
  const bool cyclic = m.spec.repeat == guidance::Repeat::kCyclic;
  std::printf("mission %s: %zu waypoints, flown %s\n", m.spec.name.c_str(), m.spec.waypoints.size(),
              cyclic ? "cyclically (figures for one lap)" : "once");
  std::printf("  duration      %8.2f s\n", s.duration_s);
  std::printf("  path length   %8.2f m\n", s.length_m);
  std::printf("  max speed     %8.3f m/s\n", s.max_speed_mps);
  std::printf("  max accel     %8.3f m/s^2\n", s.max_accel_mps2);
  std::printf("  max tilt      %8.3f deg\n", tilt_deg);
  print_slowed(m);
  print_notes(m.spec);
}

// `mission import PLAN --out MISSION.yaml`: a plan converted and checked,
// written as aerie's YAML.
void run_import(const MissionOptions& o) {
  if (std::filesystem::path(o.mission).extension() != ".plan") {
    throw CommandError(o.mission + ": expected a QGroundControl plan file (.plan)");
  }
  const runtime::CheckedMission m = plan(o);
  std::string header = "Imported from " + std::filesystem::path(o.mission).filename().string() +
                       " by aerie mission import.";
  for (const std::string& note : m.spec.notes) header += "\n" + note;
  write_file_atomically(o.out, guidance::to_yaml(m.spec, header));
  std::printf("mission %s: %zu waypoints written to %s\n", m.spec.name.c_str(),
              m.spec.waypoints.size(), o.out.c_str());
  print_slowed(m);
  print_notes(m.spec);
}

// `mission export MISSION --format plan --out FILE.plan`.
void run_export(const MissionOptions& o) {
  const auto origin = station_origin(o);
  if (!origin) {
    throw CommandError(
        "mission export: give the station position the plan's home is at: --origin LAT,LON,ALT "
        "or --scenario FILE");
  }
  const runtime::CheckedMission m = plan(o);
  write_file_atomically(o.out, guidance::export_plan(m.spec, *origin));
  std::printf("mission %s: %zu waypoints written to %s\n", m.spec.name.c_str(),
              m.spec.waypoints.size(), o.out.c_str());
}

void add_origin_options(CLI::App* c, MissionOptions& o) {
  c->add_option("--origin", o.origin,
                "Station origin LAT,LON,ALT [deg, deg, m above the ellipsoid] that geodetic "
                "waypoints and plans are converted around (default: a plan's planned home)")
      ->delimiter(',')
      ->expected(3);
  c->add_option("--scenario", o.scenario, "Take the station origin from this scenario file");
}

void run_plan(const MissionOptions& o) {
  const runtime::CheckedMission m = plan(o);
  std::ostringstream csv;
  csv << "t,px,py,pz,vx,vy,vz,ax,ay,az,jx,jy,jz,sx,sy,sz,yaw,yaw_rate\n";
  csv.precision(9);
  const double T = m.trajectory.duration();
  const auto n = static_cast<long>(std::floor(T * o.rate_hz + 1e-9));
  auto row = [&](double t) {
    const msgs::TrajectoryPoint p = m.trajectory.sample(t);
    csv << t;
    for (const auto* v : {&p.p_WB, &p.v_WB, &p.a_WB, &p.j_WB, &p.s_WB}) {
      csv << ',' << v->x() << ',' << v->y() << ',' << v->z();
    }
    csv << ',' << p.yaw << ',' << p.yaw_rate << '\n';
  };
  for (long k = 0; k <= n; ++k) row(static_cast<double>(k) / o.rate_hz);
  if (static_cast<double>(n) / o.rate_hz < T - 1e-9) row(T);
  write_file_atomically(o.out, csv.str());
}

}  // namespace

void add_mission_commands(CLI::App& app) {
  auto opts = std::make_shared<MissionOptions>();
  CLI::App* mission = app.add_subcommand("mission", "Check or plan a waypoint mission");
  mission->require_subcommand(1);

  CLI::App* check = mission->add_subcommand(
      "check", "Plan a mission and report its duration, length, peak speed, acceleration, tilt");
  check->add_option("MISSION", opts->mission, "Mission YAML or QGroundControl .plan file")
      ->required();
  check->add_option("--vehicle", opts->vehicle, "Vehicle YAML (default: vehicles/pelican.yaml)");
  check->add_flag("--json", opts->json, "Print one JSON object");
  add_origin_options(check, *opts);
  check->callback([opts] { run_check(*opts); });

  CLI::App* planc = mission->add_subcommand("plan", "Sample a mission trajectory into a CSV file");
  planc->add_option("MISSION", opts->mission, "Mission YAML or QGroundControl .plan file")
      ->required();
  planc->add_option("--vehicle", opts->vehicle, "Vehicle YAML (default: vehicles/pelican.yaml)");
  // At most 1 kHz (the fastest loop any consumer runs at): 1e7 had passed 1 GB.
  planc->add_option("--rate", opts->rate_hz, "Sample rate [Hz], from 0.1 to 1000 (default: 20)")
      ->check(finite_in(0.1, 1000.0))
      ->default_val(20.0);
  planc->add_option("--out", opts->out, "Output CSV file")->required();
  add_origin_options(planc, *opts);
  planc->callback([opts] { run_plan(*opts); });

  CLI::App* import = mission->add_subcommand(
      "import",
      "Convert a QGroundControl plan into aerie's mission YAML, or say which item it "
      "cannot honour");
  import->add_option("PLAN", opts->mission, "QGroundControl .plan file")->required();
  import->add_option("--vehicle", opts->vehicle, "Vehicle YAML (default: vehicles/pelican.yaml)");
  import->add_option("--out", opts->out, "Output mission YAML")->required();
  add_origin_options(import, *opts);
  import->callback([opts] { run_import(*opts);
});

CLI::App* exportc = mission->add_subcommand(
    "export", "Write a mission as a QGroundControl plan, the station position as its home");
exportc->add_option("MISSION", opts->mission, "Mission YAML or .plan file")->required();
exportc->add_option("--vehicle", opts->vehicle, "Vehicle YAML (default: vehicles/pelican.yaml)");
exportc->add_option("--format", opts->format, "Output format (default: plan)")
    ->check(CLI::IsMember({"plan"}))
    ->default_val("plan");
exportc->add_option("--out", opts->out, "Output .plan file")->required();
add_origin_options(exportc, *opts);
exportc->callback([opts] { run_export(*opts); });
}  // namespace aerie::cli

}  // namespace aerie::cli
