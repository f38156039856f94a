#include "sim_command.hpp"

#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "aerie/core/duration_text.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/recording/live_view.hpp"
#include "aerie/runtime/autonomy_run.hpp"
#include "aerie/runtime/autopilot_sitl.hpp"
#include "aerie/sim/scenario.hpp"
#include "cli_support.hpp"
#include "record_options.hpp"
#include "run_checkpoint.hpp"
#include "run_directory.hpp"
#include "station_commands.hpp"
#include "stop_signals.hpp"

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
  bool resume = false;
  std::string station, station_token, station_operator_token;
  std::string autopilot;  // the MAVLink address of the simulated autopilot (none: full stack)
  double realtime = 1.0;
  RecordFlags record;
  bool live = false;
  std::string live_host = "127.0.0.1";
  uint16_t live_port = 8765;
};

// `start_s`: where this process's part of the run began (a resumed run's checkpoint).
/// Why the run failed ("" when it did what was asked): a crash always; an
/// emergency landing or a grounding when the scenario injects no fault
/// (with one, they are the safe answers the scenario asks for).
std::string failed_run(const runtime::AutonomyRunReport& r, bool faults_injected) {
  if (r.crashes > 0) {
    return std::to_string(r.crashes) + " crash" + (r.crashes > 1 ? "es" : "") +
           (r.crash_reason ? " (" + *r.crash_reason + ")" : "");
  }
  if (faults_injected) return "";
  if (r.emergency_landings > 0) {
    return std::to_string(r.emergency_landings) +
           " emergency landing(s) with no fault injected (events.csv says why)";
  }
  if (r.final_state == "grounded") {
    return "grounded with no fault injected: " + r.grounded_reason.value_or("no reason recorded");
  }
  return "";
}

// Where the vehicle was left: on the pad and its charge.
std::string final_condition(const runtime::AutonomyRunReport& r) {
  if (r.crashes > 0) return "";
  char text[64];
  std::snprintf(text, sizeof text, ", %s, charge %.0f %%", r.on_pad ? "on the pad" : "off the pad",
                100.0 * r.final_soc);
  return text;
}

// null where there is no value (e.g. a 2-sigma ellipse of fewer than two touchdowns).
nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json summary_json(const runtime::AutonomyRunReport& r, double start_s) {
  nlohmann::json times = nlohmann::json::object();
  for (const auto& [state, s] : r.time_in_state_s) times[state] = s;
  nlohmann::json j = {
      {"sim_s", r.sim_s},
      {"wall_s", r.wall_s},
      {"real_time_factor", (r.sim_s - start_s) / std::max(r.wall_s, 1e-9)},
      {"flights", r.total_flights()},
      {"landed_on_pad", r.landed_on_pad},
      {"landed_off_pad", r.landed_off_pad},
      {"emergency_landings", r.emergency_landings},
      {"crashes", r.crashes},
      {"searches", r.searches},
      {"aborted_approaches", r.aborted_approaches},
      {"charge_failures", r.charge_failures},
      {"time_in_state_s", times},
      {"landing_error_2sigma_major_m", optional_json(r.landing_error_2sigma_major_m)},
      {"landing_error_2sigma_minor_m", optional_json(r.landing_error_2sigma_minor_m)},
      {"data_flight_fraction", r.data_flight_fraction},
      {"captures", r.captures},
      {"capture_bytes", r.capture_bytes},
      {"captures_refused", r.captures_refused},
      {"downlinked", r.downlinked},
      {"downlinked_bytes", r.downlinked_bytes},
      {"downlink_s", r.downlink_s},
      {"link_interruptions", r.link_interruptions},
      {"data_lost", r.data_lost},
      {"final_state", r.final_state},
      {"final_soc", r.final_soc},
      {"on_pad", r.on_pad}};
  if (r.crash_reason) j["crash_reason"] = *r.crash_reason;
  if (r.storage_error) j["storage_error"] = *r.storage_error;
  if (r.grounded_reason) j["grounded_reason"] = *r.grounded_reason;
  if (r.checkpoint_error) j["checkpoint_error"] = *r.checkpoint_error;
  if (r.payload_error) j["payload_error"] = *r.payload_error;
  if (r.link_error) j["link_error"] = *r.link_error;
  if (start_s > 0.0) j["resumed_from_s"] = start_s;
  return j;
}

// The checkpoint of the run in --out that --resume continues, checked
// against the options (a resumed run is the run as it was started).
ResumePoint resume_point(const SimOptions& o) {
  if (o.out.empty()) throw CommandError("--resume: give the run's directory with --out");
  if (o.force) throw CommandError("--resume and --force: give one of them, not both");
  if (!o.scenario.empty() || o.seed || !o.overrides.empty()) {
    throw CommandError("--resume continues the run in " + o.out +
                       " as it was started; give no SCENARIO, --seed or --set with it");
  }
  const fs::path file = fs::path(o.out) / "checkpoint.sqlite";
  if (!fs::exists(file)) {
    throw CommandError(file.string() +
                       ": no checkpoint to resume from (the run stopped before the vehicle first "
                       "came to rest on the ground, or " +
                       o.out + " holds no run of aerie sim)");
  }
  return read_checkpoint(file);
}

// The effective scenario of a resumed run must be the one the run wrote.
void check_same_scenario(const std::string& out, const sim::Scenario& scenario) {
  const fs::path written = fs::path(out) / "scenario.yaml";
  std::ifstream in(written, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw CommandError(written.string() + ": cannot read it");
  if (text != scenario.effective_yaml) {
    throw CommandError(written.string() +
                       ": the run's scenario files have changed since it started (its scenario "
                       "no longer loads to this file); it cannot be resumed");
  }
}

// `--autopilot`: the simulated vehicle behind a MAVLink autopilot, flown by
// a companion computer on the far side (runtime/autopilot_sitl.hpp).
void run_autopilot_sim(const SimOptions& o, const sim::Scenario& scenario,
                       const runtime::VehicleConfig& vehicle, double duration_s) {
  if (!o.record.file.empty() || o.live)
    throw CommandError(
        "--autopilot: the run is recorded on the companion's side; give no --record or --live "
        "with it");
  if (o.resume || !o.station.empty() || o.flights > 0)
    throw CommandError(
        "--autopilot: the companion computer flies the missions, talks to the station and "
        "counts the flights; give no --resume, --station or --flights with it");
  if (!std::isfinite(o.realtime) || o.realtime < 0.0)
    throw CommandError(
        "--realtime: expected simulated seconds per wall second, 0 or more (0: as "
        "fast as it goes)");
  auto address = mavlink::parse_link_address(o.autopilot);
  if (!address) throw CommandError("--autopilot: " + address.error().message);
  std::unique_ptr<RunDirectory> out;
  if (!o.out.empty()) {
    out = std::make_unique<RunDirectory>(o.out, o.force);
    out->write_scenario(scenario.effective_yaml);
  }
  runtime::AutopilotSitlOptions ao;
  ao.address = *address;
  // The autopilot the vehicle file says it carries (PX4 without one).
  if (vehicle.companion) ao.commander.autopilot = vehicle.companion->autopilot;
  ao.duration_s = duration_s;
  ao.realtime = o.realtime;
  ao.on_listening = [&](uint16_t port) {
    std::fprintf(stderr,
                 "autopilot: %s rules, listening on %s:%u (MAVLink over UDP; camera: "
                 "sitl://%s:%u)\n",
                 ao.commander.autopilot == mavlink::Autopilot::kPx4 ? "PX4" : "ArduCopter",
                 address->host.c_str(), port, address->host.c_str(), port);
  };
  ao.on_event = [](const autopilot::CommanderEvent& e) {
    std::fprintf(stderr, "  %9.2f s  %s\n", e.t.seconds(), e.text.c_str());
  };
  const StopSignals signals;
  ao.stop_requested = [] { return stop_signal() != 0; };
  auto report = runtime::run_autopilot_sitl(vehicle, scenario, ao);
  if (!report) throw CommandError(report.error().message);
  const auto& r = *report;
  nlohmann::json j = {{"autopilot", mavlink::to_string(ao.commander.autopilot)},
                      {"sim_s", r.sim_s},
                      {"wall_s", r.wall_s},
                      {"max_lag_s", r.max_lag_s},
                      {"liftoffs", r.liftoffs},
                      {"touchdowns", r.touchdowns},
                      {"touchdowns_on_pad", r.touchdowns_on_pad},
                      {"crashes", r.crash_reason ? 1 : 0},
                      {"setpoints", r.link.setpoints},
                      {"setpoints_refused", r.link.setpoints_refused},
                      {"commands", r.link.commands},
                      {"landing_targets", r.link.landing_targets},
                      {"frames_in", r.parser.frames},
                      {"bad_checksum", r.parser.bad_checksum},
                      {"camera_frames", r.camera.frames},
                      {"camera_frames_dropped", r.camera.frames_dropped}};
  if (r.crash_reason) j["crash_reason"] = *r.crash_reason;
  if (r.interrupted) j["interrupted"] = stop_signal_name();
  if (out) out->summary(j.dump(2) + "\n");
  if (o.json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::printf(
        "%s: %s simulated behind the autopilot in %.1f s (behind its pace by %.2f s at "
        "most)\n",
        scenario.name.c_str(), format_duration(Duration::seconds(r.sim_s)).c_str(), r.wall_s,
        r.max_lag_s);
    std::printf("  liftoffs %d, touchdowns %d (%d on the pad)%s\n", r.liftoffs, r.touchdowns,
                r.touchdowns_on_pad,
                r.crash_reason ? (", crashed: " + *r.crash_reason).c_str() : "");
    std::printf("  link: %llu setpoints (%llu refused), %llu commands; camera: %llu frames sent\n",
                static_cast<unsigned long long>(r.link.setpoints),
                static_cast<unsigned long long>(r.link.setpoints_refused),
                static_cast<unsigned long long>(r.link.commands),
                static_cast<unsigned long long>(r.camera.frames));
  }
  if (r.crash_reason) throw RunFailed("crashed: " + *r.crash_reason);
  if (r.interrupted) throw ExitRequest(128 + stop_signal());
}

// `--live`: the run paced and served to Foxglove (null without --live).
std::unique_ptr<recording::LiveView> start_live(const SimOptions& o) {
  if (!o.live) return nullptr;
  recording::LiveOptions lo;
  lo.host = o.live_host;
  lo.port = o.live_port;
  lo.realtime = o.realtime;
  lo.image_rate_hz = o.record.image_hz;
  auto live = recording::LiveView::start(lo);
  if (!live) throw CommandError(live.error().message);
  std::fprintf(stderr,
               "live: ws://%s:%u (Foxglove WebSocket, subprotocol foxglove.websocket.v1), %g x "
               "real time\n",
               o.live_host.c_str(), (*live)->port(), o.realtime);
  return std::move(live).value();
}

void run_sim(const SimOptions& o) {
  std::optional<ResumePoint> resume;
  std::string scenario_path;
  std::vector<std::string> overrides;
  if (o.resume) {
    resume = resume_point(o);
    scenario_path = resume->scenario_path;
    overrides = resume->overrides;
  } else {
    scenario_path = o.scenario.empty() ? config_path("scenarios/outdoor-4h.yaml") : o.scenario;
    overrides = o.overrides;
    if (o.seed) overrides.push_back("seed=" + std::to_string(*o.seed));
  }
  auto scenario = sim::load_scenario(scenario_path, overrides);
  if (!scenario) throw CommandError(scenario.error().message);
  if (resume) check_same_scenario(o.out, *scenario);
  const double start_s = resume ? resume->checkpoint.t.seconds() : 0.0;
  auto vehicle = runtime::load_vehicle_config(scenario->vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  auto mission = guidance::load_mission_file(scenario->mission_path,
                                             runtime::mission_context(*scenario, *vehicle));
  if (!mission) throw CommandError(mission.error().message);
  runtime::AutonomyRunOptions ro;
  if (!o.duration.empty()) {
    auto d = parse_duration(o.duration);
    if (!d) throw CommandError("--duration: " + d.error().message);
    ro.duration_s = d->seconds();
  } else if (resume) {
    ro.duration_s = resume->duration_s;
  } else if (scenario->duration) {
    ro.duration_s = scenario->duration->seconds();
  } else {
    throw CommandError(scenario_path + ": the scenario has no duration; give --duration");
  }
  if (resume && ro.duration_s <= start_s) {
    throw CommandError(o.out + ": the run has already reached " +
                       format_duration(Duration::seconds(ro.duration_s)) +
                       "; give a longer --duration to continue it");
  }
  if (!o.autopilot.empty()) return run_autopilot_sim(o, *scenario, *vehicle, ro.duration_s);
  if (o.flights < 0) throw CommandError("--flights: expected a number of flights >= 1");
  ro.max_flights = o.flights > 0 || !resume ? o.flights : resume->max_flights;
  std::unique_ptr<RunDirectory> out;
  if (!o.out.empty()) {
    out = resume ? std::make_unique<RunDirectory>(o.out, resume->sizes)
                 : std::make_unique<RunDirectory>(o.out, o.force);
    ro.storage_path = out->storage_path();
    ro.payload_dir = out->payload_path();
    if (!resume) out->write_scenario(scenario->effective_yaml);
    ro.on_event = [&](const autonomy::EventRecord& e) { out->event(e); };
    ro.on_flight = [&](const runtime::ScoredFlight& f) { out->flight(f); };
    ro.on_sample = [&](const runtime::RunSample& s) { out->sample(s); };
    ro.checkpoint_path = out->checkpoint_path();
    ro.checkpoint_note = [&](const runtime::RunCheckpoint& cp) {
      // The scenario by its absolute path: a resume may start from elsewhere.
      return checkpoint_note(ResumePoint{cp, fs::absolute(scenario_path).string(), overrides,
                                         ro.duration_s, ro.max_flights, out->sizes()});
    };
  }
  if (resume) ro.resume = resume->checkpoint;
  // The landing station: the one given, or one of the run's own.
  std::unique_ptr<station::Server> embedded;
  fs::path station_dir;
  if (!o.station.empty()) {
    if (o.station_token.empty())
      throw CommandError("--station: give the vehicle's token file with --station-token");
    auto token = station::Tokens::read_file(o.station_token);
    if (!token) throw CommandError(token.error().message);
    ro.station_url = o.station;
    ro.station_token = *token;
    if (!o.station_operator_token.empty()) {
      auto op = station::Tokens::read_file(o.station_operator_token);
      if (!op) throw CommandError(op.error().message);
      ro.station_operator_token = *op;
    } else if (!scenario->operator_actions.empty()) {
      throw CommandError(
          "--station: the scenario's operator: timeline needs the station's operator token "
          "(--station-operator-token FILE)");
    }
  } else if (vehicle->payload || !scenario->operator_actions.empty()) {
    station_dir = out ? fs::path(o.out) / "station"
                      : fs::temp_directory_path() / ("aerie_station_" + std::to_string(::getpid()));
    if (!out) fs::remove_all(station_dir);
    embedded = start_embedded_station(station_dir, *vehicle, scenario->pad.size_m);
    ro.station_url = embedded->url();
    ro.station_token = embedded->tokens().vehicle();
    ro.station_operator_token = embedded->tokens().operator_token();
  }
  ro.keep_events = false;  // streamed to events.csv; the summary needs only counts
  const std::unique_ptr<recording::FlightRecorder> recorder = open_recorder(o.record, o.force);
  const std::unique_ptr<recording::LiveView> live = start_live(o);
  runtime::RunObservers observers;
  observers.add(recorder.get());
  observers.add(live.get());
  if (!observers.empty()) ro.observer = &observers;
  const StopSignals signals;
  ro.stop_requested = [] { return stop_signal() != 0; };
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto wall_start = std::chrono::steady_clock::now();
  double next_resources_s = start_s;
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
  if (embedded) embedded->stop();
  if (embedded && !out) fs::remove_all(station_dir);
  if (tty) std::fprintf(stderr, "\n");
  if (!report) throw CommandError(scenario_path + ": " + report.error().message);
  // The recording is finished now; a failure to write it fails the command
  // once the run's other files are written.
  const Status recorded = recorder ? recorder->close() : Status{};
  const auto& r = *report;
  nlohmann::json summary = summary_json(r, start_s);
  summary["navigation"] = sim::to_string(scenario->navigation);
  if (r.interrupted) summary["interrupted"] = stop_signal_name();
  if (out) {
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_start;
    out->resources(r.sim_s, wall.count(), r.total_flights());
    out->summary(summary.dump(2) + "\n");
  }
  if (o.json) {
    std::cout << summary.dump() << std::endl;
  } else {
    std::printf("%s: %s simulated in %.1f s (%.0fx real time)\n", scenario->name.c_str(),
                format_duration(Duration::seconds(r.sim_s)).c_str(), r.wall_s,
                r.sim_s / std::max(r.wall_s, 1e-9));
    std::printf("  navigation %s\n", scenario->navigation == sim::Navigation::kTruth
                                         ? "truth (the simulator's true state and pad pose)"
                                         : "ekf (the vehicle's EKF and the landing vision)");
    std::printf("  flights %d: %d on the pad, %d off it, %d emergency landings, %d crashes\n",
                r.total_flights(), r.landed_on_pad, r.landed_off_pad, r.emergency_landings,
                r.crashes);
    std::printf("  searches %d, aborted approaches %d, charge failures %d\n", r.searches,
                r.aborted_approaches, r.charge_failures);
    if (r.landing_error_2sigma_major_m && r.landing_error_2sigma_minor_m) {
      std::printf("  landing error 2-sigma %.3f m x %.3f m;", *r.landing_error_2sigma_major_m,
                  *r.landing_error_2sigma_minor_m);
    } else {
      std::printf("  landing error 2-sigma none (%zu touchdowns needed);",
                  runtime::kMinTouchdownsFor2Sigma);
    }
    std::printf(" %.1f %% of the time collecting data\n", 100.0 * r.data_flight_fraction);
    if (r.captures > 0 || r.captures_refused > 0) {
      std::printf("  thermal captures %lld (%.1f MB)", static_cast<long long>(r.captures),
                  static_cast<double>(r.capture_bytes) * 1e-6);
      if (r.captures_refused > 0)
        std::printf(", %lld refused by a full store", static_cast<long long>(r.captures_refused));
      std::printf("; %lld downlinked (%.1f MB in %.0f s on the pad), %lld lost\n",
                  static_cast<long long>(r.downlinked),
                  static_cast<double>(r.downlinked_bytes) * 1e-6, r.downlink_s,
                  static_cast<long long>(r.data_lost));
    }
    std::printf("  final state %s%s%s\n", r.final_state.c_str(),
                r.crash_reason ? (" (crash: " + *r.crash_reason + ")").c_str() : "",
                final_condition(r).c_str());
    if (resume)
      std::printf("  resumed from its checkpoint at %s\n",
                  format_duration(Duration::seconds(start_s)).c_str());
    if (out) std::printf("  written to %s\n", o.out.c_str());
    if (recorder)
      std::printf("  recorded to %s (%.1f MB)\n", recorder->path().c_str(),
                  static_cast<double>(recorder->bytes()) * 1e-6);
    if (embedded && out)
      std::printf("  its landing station's console: aerie station serve --data %s\n",
                  station_dir.c_str());
    if (r.checkpoint_error)
      std::printf("  last checkpoint not written: %s\n", r.checkpoint_error->c_str());
    if (r.interrupted) std::printf("  stopped early by a signal\n");
  }
  // The run's files are written; a storage failure still fails the command.
  if (r.storage_error) throw CommandError("storage: " + *r.storage_error);
  if (r.payload_error) throw CommandError("payload: " + *r.payload_error);
  if (!recorded) throw CommandError("--record: " + recorded.error().message);
  if (const std::string why = failed_run(r, !scenario->faults.empty()); !why.empty()) {
    throw RunFailed(why);
  }
  if (r.interrupted) throw ExitRequest(128 + stop_signal());
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* s = app.add_subcommand(
      "sim", "Run the whole autonomous system in SITL: flights, landings, charging, for hours");
  s->add_option("SCENARIO", o->scenario, "Scenario YAML (default: scenarios/outdoor-4h.yaml)");
  s->add_option("--duration", o->duration,
                "How long to run, e.g. 4h, 90m (default: the scenario's)");
  s->add_option("--seed", o->seed, "Random seed (overrides the scenario's)")
      ->check(CLI::Validator(
          [](const std::string& v) {
            // CLI11 would wrap "-1" to 2^64 - 1 in an unsigned option.
            const bool digits =
                !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
            return digits ? std::string() : "expected a non-negative integer, got '" + v + "'";
          },
          "UINT"));
  s->add_option("--set", o->overrides, "Override a scenario key: KEY=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--flights", o->flights,
                "Stop after this many flights (on the pad, after the last charge), "
                "even before the duration");
  s->add_option("--out", o->out,
                "Directory for summary.json, flights.csv, events.csv, resources.csv, "
                "scenario.yaml, engine.sqlite, checkpoint.sqlite, payload/ and station/ "
                "(refused when it holds files)");
  s->add_flag("--force", o->force, "Replace the run files a previous run left in --out");
  s->add_flag("--resume", o->resume,
              "Continue the run in --out from its last checkpoint (the vehicle at rest on the "
              "ground), up to --duration");
  s->add_option("--station", o->station,
                "A running landing station to check in with and downlink to, e.g. "
                "http://127.0.0.1:8620 (default: one of the run's own, under --out/station)");
  s->add_option("--station-token", o->station_token,
                "The vehicle's token file of --station (its DATA/tokens/vehicle.token)");
  s->add_option("--station-operator-token", o->station_operator_token,
                "The operator's token file of --station (DATA/tokens/operator.token), with which "
                "the scenario's operator: timeline is carried out");
  s->add_option("--autopilot", o->autopilot,
                "Fly no onboard software: expose the simulated vehicle as a PX4-like MAVLink "
                "autopilot listening on udp://HOST:PORT, its camera on sitl://HOST:PORT (TCP), "
                "for a companion computer (aerie vehicle)");
  s->add_option("--realtime", o->realtime,
                "With --autopilot or --live: simulated seconds per wall second (0: as fast as "
                "it goes)")
      ->default_val(1.0);
  s->add_flag("--live", o->live,
              "Serve the run over the Foxglove WebSocket protocol while it runs, paced by "
              "--realtime (docs/recording.md)");
  s->add_option("--live-host", o->live_host,
                "With --live: the address to listen on (other than loopback exposes the run to "
                "the network)")
      ->default_val("127.0.0.1");
  s->add_option("--live-port", o->live_port, "With --live: the TCP port (0: any free one)")
      ->default_val(8765);
  add_record_options(s, o->record);
  s->add_flag("--json", o->json, "Print the summary as one JSON object");
  s->callback([o] { run_sim(*o); });
}

}  // namespace aerie::cli
