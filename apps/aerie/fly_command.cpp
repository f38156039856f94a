#include "fly_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/fly.hpp"
#include "aerie/sim/scenario.hpp"
#include "cli_support.hpp"
#include "record_options.hpp"

namespace aerie::cli {
namespace {

struct FlyOptions {
  std::string mission;
  std::string scenario;
  std::vector<std::string> overrides;
  bool json = false;
  std::string state = "ekf";
  RecordFlags record;
  bool force = false;
};

void print_flight(const guidance::MissionSpec& mission, const sim::Scenario& scenario,
                  const runtime::FlyOptions& fo, const runtime::FlightReport& r) {
  std::printf("flight of %s (scenario %s)\n", mission.name.c_str(), scenario.name.c_str());
  std::printf("  duration          %8.1f s simulated in %.2f s (%.0fx real time)\n", r.sim_s,
              r.wall_s, r.sim_s / std::max(r.wall_s, 1e-9));
  std::printf("  tracking error    %8.3f m RMS, %.3f m max\n", r.tracking_rms_m, r.tracking_max_m);
  std::printf("  max tilt          %8.2f deg\n", r.max_tilt_deg);
  std::printf("  touchdown error   %8.3f m from home\n", r.touchdown_error_m);
  if (fo.state == runtime::StateSourceKind::kEkf) {
    std::printf("  estimate error    %8.3f m RMS (raw GPS %.3f m), velocity %.3f m/s RMS\n",
                r.estimate_rms_m, r.gps_rms_m, r.estimate_vel_rms_mps);
  }
  std::printf("  crashed           %8s%s\n", r.crashed ? "yes" : "no",
              r.crashed ? (" (" + r.crash_reason + ")").c_str() : "");
  std::printf("  mission flown     %8s\n", r.mission_flown ? "yes" : "no");
  if (!r.failure.empty()) std::printf("  note              %s\n", r.failure.c_str());
  std::fflush(stdout);
}

/// Why the flight is a failed run ("" when it did what was asked): a crash,
/// no landing, a mission not flown, or a landing away from home. When the
/// scenario injects faults, a safe landing short of the mission, wherever
/// it is, is the answer asked for.
std::string failed_run(const runtime::FlightReport& r, const runtime::FlyOptions& options,
                       bool faults_injected) {
  if (r.crashed) return "the vehicle crashed (" + r.crash_reason + ")";
  if (!r.landed) return "the flight did not end on the ground: " + r.failure;
  if (faults_injected) return "";
  if (!r.mission_flown) {
    return "the mission was not flown" + (r.failure.empty() ? "" : ": " + r.failure);
  }
  if (!r.landed_home) {
    char why[160];
    std::snprintf(why, sizeof why, "it landed %.1f m from home, farther than the %.0f m allowed",
                  r.touchdown_error_m, options.max_touchdown_error_m);
    return why;
  }
  return "";
}

void run_fly(const FlyOptions& o) {
  const std::string scenario_path =
      o.scenario.empty() ? config_path("scenarios/default.yaml") : o.scenario;
  auto scenario = sim::load_scenario(scenario_path, o.overrides);
  if (!scenario) throw CommandError(scenario.error().message);
  auto vehicle = runtime::load_vehicle_config(scenario->vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  auto mission =
      guidance::load_mission_file(o.mission, runtime::mission_context(*scenario, *vehicle));
  if (!mission) throw CommandError(mission.error().message);
  runtime::FlyOptions fo;
  fo.state = o.state == "truth" ? runtime::StateSourceKind::kTruth : runtime::StateSourceKind::kEkf;
  const std::unique_ptr<recording::FlightRecorder> recorder = open_recorder(o.record, o.force);
  fo.observer = recorder.get();
  auto report = runtime::fly(*vehicle, *scenario, *mission, fo);
  if (!report) throw CommandError(o.mission + ": " + report.error().message);
  if (recorder) close_recorder(*recorder, o.json);
  const runtime::FlightReport& r = *report;
  if (o.json) {
    nlohmann::json j = {{"sim_s", r.sim_s},
                        {"wall_s", r.wall_s},
                        {"tracking_rms_m", r.tracking_rms_m},
                        {"tracking_max_m", r.tracking_max_m},
                        {"max_tilt_deg", r.max_tilt_deg},
                        {"touchdown_error_m", r.touchdown_error_m},
                        {"crashed", r.crashed},
                        {"landed", r.landed},
                        {"position_held", r.position_held},
                        {"mission_flown", r.mission_flown},
                        {"state", o.state}};
    if (fo.state == runtime::StateSourceKind::kEkf) {
      j["estimate_rms_m"] = r.estimate_rms_m;
      j["estimate_vel_rms_mps"] = r.estimate_vel_rms_mps;
      j["gps_rms_m"] = r.gps_rms_m;
    }
    if (r.crashed) j["crash_reason"] = r.crash_reason;
    if (!r.failure.empty()) j["failure"] = r.failure;
    std::cout << j.dump() << std::endl;
  } else {
    print_flight(*mission, *scenario, fo, r);
  }
  if (const std::string why = failed_run(r, fo, !scenario->faults.empty()); !why.empty()) {
    throw RunFailed(why);
  }
}

}  // namespace

void add_fly_command(CLI::App& app) {
  auto opts = std::make_shared<FlyOptions>();
  CLI::App* fly = app.add_subcommand(
      "fly", "Fly a mission in SITL: take off from the pad, fly it, return and land at home");
  fly->add_option("MISSION", opts->mission, "Mission YAML or QGroundControl .plan file")
      ->required();
  fly->add_option("--scenario", opts->scenario,
                  "Scenario YAML (default: scenarios/default.yaml, still air)");
  fly->add_option("--set", opts->overrides, "Override a scenario key: KEY=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  fly->add_option("--state", opts->state,
                  "State source of the controllers: truth or ekf (default: ekf)")
      ->check(CLI::IsMember({"truth", "ekf"}));
  add_record_options(fly, opts->record);
  fly->add_flag("--force", opts->force, "Replace the --record file if it exists");
  fly->add_flag("--json", opts->json, "Print one JSON object");
  fly->callback([opts] { run_fly(*opts); });
}

}  // namespace aerie::cli
