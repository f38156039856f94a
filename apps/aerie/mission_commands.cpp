#include "mission_commands.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/transfer.hpp"
#include "aerie/runtime/mission_check.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "cli_support.hpp"

namespace aerie::cli {
namespace {

struct MissionOptions {
  std::string mission;
  std::string vehicle;
  bool json = false;
  double rate_hz = 20.0;
  std::string out;
};

runtime::CheckedMission plan(const MissionOptions& o) {
  const std::string vehicle_path =
      o.vehicle.empty() ? config_path("vehicles/pelican.yaml") : o.vehicle;
  auto vehicle = runtime::load_vehicle_config(vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  auto spec = guidance::load_mission_file(o.mission);
  if (!spec) throw CommandError(spec.error().message);
  auto m = runtime::check_mission(*spec, *vehicle);
  if (!m) throw CommandError(m.error().message);
  return std::move(m).value();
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
                        {"slowed", slowed_json(m)}};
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
  check->add_option("MISSION", opts->mission, "Mission YAML file")->required();
  check->add_option("--vehicle", opts->vehicle, "Vehicle YAML (default: vehicles/pelican.yaml)");
  check->add_flag("--json", opts->json, "Print one JSON object");
  check->callback([opts] { run_check(*opts); });

  CLI::App* planc = mission->add_subcommand("plan", "Sample a mission trajectory into a CSV file");
  planc->add_option("MISSION", opts->mission, "Mission YAML file")->required();
  planc->add_option("--vehicle", opts->vehicle, "Vehicle YAML (default: vehicles/pelican.yaml)");
  // At most 1 kHz (the fastest loop any consumer runs at): 1e7 had passed 1 GB.
  planc->add_option("--rate", opts->rate_hz, "Sample rate [Hz], from 0.1 to 1000 (default: 20)")
      ->check(finite_in(0.1, 1000.0))
      ->default_val(20.0);
  planc->add_option("--out", opts->out, "Output CSV file")->required();
  planc->callback([opts] { run_plan(*opts); });
}

}  // namespace aerie::cli
