#include "sim_command.hpp"

#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "aerie/core/duration_text.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/autonomy_run.hpp"
#include "aerie/sim/scenario.hpp"
#include "cli_support.hpp"
#include "run_directory.hpp"

namespace aerie::cli {
namespace {

namespace fs = std::filesystem;

struct SimOptions {
  std::string scenario;
  std::string duration;
  std::optional<uint64_t> seed;
  std::vector<std::string> overrides;
  std::string out;
  int flights = 0;
  bool json = false;
  bool force = false;
};

// SIGINT and SIGTERM end a run cleanly: at the next engine tick, with
// every file written.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signo) {
  g_stop_signal = signo;
}

// Installs the handlers for the lifetime of a run.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &sa, &old_[i]);
  }
  ~StopSignals() {
    for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &old_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr int kSignals[2] = {SIGINT, SIGTERM};
  struct sigaction old_[2]{};
};

nlohmann::json summary_json(const runtime::AutonomyRunReport& r) {
  nlohmann::json times = nlohmann::json::object();
  for (const auto& [state, s] : r.time_in_state_s) times[state] = s;
  nlohmann::json j = {{"sim_s", r.sim_s},
                      {"wall_s", r.wall_s},
                      {"real_time_factor", r.sim_s / std::max(r.wall_s, 1e-9)},
                      {"flights", static_cast<int>(r.flights.size())},
                      {"landed_on_pad", r.landed_on_pad},
                      {"landed_off_pad", r.landed_off_pad},
                      {"emergency_landings", r.emergency_landings},
                      {"crashes", r.crashes},
                      {"searches", r.searches},
                      {"aborted_approaches", r.aborted_approaches},
                      {"charge_failures", r.charge_failures},
                      {"time_in_state_s", times},
                      {"landing_error_2sigma_major_m", r.landing_error_2sigma_major_m},
                      {"landing_error_2sigma_minor_m", r.landing_error_2sigma_minor_m},
                      {"data_flight_fraction", r.data_flight_fraction},
                      {"final_state", r.final_state}};
  if (r.crash_reason) j["crash_reason"] = *r.crash_reason;
  if (r.storage_error) j["storage_error"] = *r.storage_error;
  if (r.grounded_reason) j["grounded_reason"] = *r.grounded_reason;
  return j;
}

void run_sim(const SimOptions& o) {
  const std::string scenario_path =
      o.scenario.empty() ? config_path("scenarios/outdoor-4h.yaml") : o.scenario;
  std::vector<std::string> overrides = o.overrides;
  if (o.seed) overrides.push_back("seed=" + std::to_string(*o.seed));
  auto scenario = sim::load_scenario(scenario_path, overrides);
  if (!scenario) throw CommandError(scenario.error().message);
  auto vehicle = runtime::load_vehicle_config(scenario->vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  auto mission = guidance::load_mission_file(scenario->mission_path);
  if (!mission) throw CommandError(mission.error().message);
  runtime::AutonomyRunOptions ro;
  if (!o.duration.empty()) {
    auto d = parse_duration(o.duration);
    if (!d) throw CommandError("--duration: " + d.error().message);
    ro.duration_s = d->seconds();
  } else if (scenario->duration) {
    ro.duration_s = scenario->duration->seconds();
  } else {
    throw CommandError(scenario_path + ": the scenario has no duration; give --duration");
  }
  if (o.flights < 0) throw CommandError("--flights: expected a number of flights >= 1");
  ro.max_flights = o.flights;
  std::unique_ptr<RunDirectory> out;
  if (!o.out.empty()) {
    out = std::make_unique<RunDirectory>(o.out, o.force);
    ro.storage_path = out->storage_path();
    out->write_scenario(scenario->effective_yaml);
    ro.on_event = [&](const autonomy::EventRecord& e) { out->event(e); };
    ro.on_flight = [&](const runtime::ScoredFlight& f) { out->flight(f); };
  }
  ro.keep_events = false;  // streamed to events.csv; the summary needs only counts
  const StopSignals signals;
  ro.stop_requested = [] { return g_stop_signal != 0; };
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto wall_start = std::chrono::steady_clock::now();
  double next_resources_s = 0.0;
  ro.progress = [&](double t, int flights) {
    if (out && t >= next_resources_s) {
      next_resources_s = t + 3600.0;
      // glibc keeps freed heap pages; a run of days fragments the heap into
      // many, and its RSS creeps up though the live heap does not grow
      // (measured: heaptrack's peak heap is flat). Hand them back hourly.
      malloc_trim(0);
      const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_start;
      out->resources(t, wall.count(), flights);
    }
    if (o.json && !tty) return;
    if (tty) {
      std::fprintf(stderr, "\r  %s simulated, %d flights ",
                   format_duration(Duration::seconds(t)).c_str(), flights);
    } else if (static_cast<long>(t) % 1800 < 60) {
      std::fprintf(stderr, "  %s simulated, %d flights\n",
                   format_duration(Duration::seconds(t)).c_str(), flights);
    }
  };
  auto report = runtime::run_autonomy(*vehicle, *scenario, *mission, ro);
  if (tty) std::fprintf(stderr, "\n");
  if (!report) throw CommandError(scenario_path + ": " + report.error().message);
  const auto& r = *report;
  nlohmann::json summary = summary_json(r);
  if (r.interrupted) summary["interrupted"] = g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM";
  if (out) {
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_start;
    out->resources(r.sim_s, wall.count(), static_cast<int>(r.flights.size()));
    out->summary(summary.dump(2) + "\n");
  }
  if (o.json) {
    std::cout << summary.dump() << "\n";
  } else {
    std::printf("%s: %s simulated in %.1f s (%.0fx real time)\n", scenario->name.c_str(),
                format_duration(Duration::seconds(r.sim_s)).c_str(), r.wall_s,
                r.sim_s / std::max(r.wall_s, 1e-9));
    std::printf("  flights %zu: %d on the pad, %d off it, %d emergency landings, %d crashes\n",
                r.flights.size(), r.landed_on_pad, r.landed_off_pad, r.emergency_landings,
                r.crashes);
    std::printf("  searches %d, aborted approaches %d, charge failures %d\n", r.searches,
                r.aborted_approaches, r.charge_failures);
    std::printf("  landing error 2-sigma %.3f m x %.3f m; %.1f %% of the time collecting data\n",
                r.landing_error_2sigma_major_m, r.landing_error_2sigma_minor_m,
                100.0 * r.data_flight_fraction);
    std::printf("  final state %s%s\n", r.final_state.c_str(),
                r.crash_reason ? (" (crash: " + *r.crash_reason + ")").c_str() : "");
    if (out) std::printf("  written to %s\n", o.out.c_str());
    if (r.interrupted) std::printf("  stopped early by a signal\n");
  }
  // The run's files are written; a storage failure still fails the command.
  if (r.storage_error) throw CommandError("storage: " + *r.storage_error);
  if (r.interrupted) throw ExitRequest(128 + static_cast<int>(g_stop_signal));
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* s = app.add_subcommand(
      "sim", "Run the whole autonomous system in SITL: flights, landings, charging, for hours");
  s->add_option("SCENARIO", o->scenario, "Scenario YAML (default: scenarios/outdoor-4h.yaml)");
  s->add_option("--duration", o->duration,
                "How long to run, e.g. 4h, 90m (default: the scenario's)");
  s->add_option("--seed", o->seed, "Random seed (overrides the scenario's)");
  s->add_option("--set", o->overrides, "Override a scenario key: KEY=VALUE (repeatable)");
  s->add_option("--flights", o->flights,
                "Stop after this many flights (on the pad, after the last charge), "
                "even before the duration");
  s->add_option("--out", o->out,
                "Directory for summary.json, flights.csv, events.csv, resources.csv, "
                "scenario.yaml and engine.sqlite (refused when it holds files)");
  s->add_flag("--force", o->force, "Replace the run files a previous run left in --out");
  s->add_flag("--json", o->json, "Print the summary as one JSON object");
  s->callback([o] { run_sim(*o); });
}

}  // namespace aerie::cli
