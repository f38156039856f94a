#include "sim_command.hpp"

#include <unistd.h>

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
};

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  f.close();
  if (!f) throw CommandError(p.string() + ": cannot write the file");
}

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

std::string flights_csv(const runtime::AutonomyRunReport& r) {
  std::string s =
      "flight,takeoff_s,touchdown_s,outcome,touchdown_x_m,touchdown_y_m,error_m,mission_s,search_s,"
      "min_soc,gps_error_m\n";
  char line[256];
  for (const auto& f : r.flights) {
    if (f.has_touchdown) {
      std::snprintf(line, sizeof line, "%d,%.2f,%.2f,%s,%.4f,%.4f,%.4f,%.2f,%.2f,%.4f,%.3f\n",
                    f.engine.number, f.engine.takeoff_s, f.engine.touchdown_s, f.outcome.c_str(),
                    f.touchdown_P.x(), f.touchdown_P.y(), f.error_m, f.engine.mission_s,
                    f.engine.search_s, f.engine.min_soc, f.gps_error_m);
    } else {
      std::snprintf(line, sizeof line, "%d,%.2f,,%s,,,,%.2f,%.2f,%.4f,\n", f.engine.number,
                    f.engine.takeoff_s, f.outcome.c_str(), f.engine.mission_s, f.engine.search_s,
                    f.engine.min_soc);
    }
    s += line;
  }
  return s;
}

// A CSV field (RFC 4180): quoted, with quotes doubled, when it holds a
// comma, a quote or a line break.
std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string events_csv(const runtime::AutonomyRunReport& r) {
  std::string s = "t_s,event,from_state,to_state,detail\n";
  char line[256];
  for (const auto& e : r.events) {
    std::snprintf(line, sizeof line, "%.2f,%s,%s,%s,", e.t_s, e.event.c_str(), e.from.c_str(),
                  e.to.c_str());
    s += line + csv_field(e.detail) + "\n";
  }
  return s;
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
  fs::path out;
  if (!o.out.empty()) {
    out = o.out;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec)
      throw CommandError(out.string() + ": cannot create the output directory (" + ec.message() +
                         ")");
    ro.storage_path = (out / "engine.sqlite").string();
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(ro.storage_path + suffix, ec);
    write_file(out / "scenario.yaml", scenario->effective_yaml);
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  ro.progress = [&](double t, int flights) {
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
  const nlohmann::json summary = summary_json(r);
  if (!out.empty()) {
    write_file(out / "summary.json", summary.dump(2) + "\n");
    write_file(out / "flights.csv", flights_csv(r));
    write_file(out / "events.csv", events_csv(r));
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
    if (!out.empty()) std::printf("  written to %s\n", out.string().c_str());
  }
  // The run's files are written; a storage failure still fails the command.
  if (r.storage_error) throw CommandError("storage: " + *r.storage_error);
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
                "Directory for summary.json, flights.csv, events.csv, scenario.yaml");
  s->add_flag("--json", o->json, "Print the summary as one JSON object");
  s->callback([o] { run_sim(*o); });
}

}  // namespace aerie::cli
