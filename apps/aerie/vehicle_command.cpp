#include "vehicle_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "aerie/core/duration_text.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/companion_run.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/station/tokens.hpp"
#include "cli_support.hpp"
#include "run_directory.hpp"
#include "stop_signals.hpp"

namespace aerie::cli {
namespace {

struct VehicleOptions {
  std::string site;
  std::string vehicle;  // in place of the site file's
  std::string mavlink, camera;
  std::string duration;
  int flights = 0;
  std::vector<std::string> overrides;
  std::string out;
  std::string station, station_token;
  bool force = false;
  bool json = false;
};

// The camera as given; none given: the simulator's sitl:// channel on the
// autopilot's own host and port (where `aerie sim --autopilot` serves it).
std::string camera_source(const VehicleOptions& o, const mavlink::LinkAddress& autopilot) {
  if (!o.camera.empty()) return o.camera;
  if (autopilot.kind == mavlink::LinkAddress::Kind::kSerial)
    throw CommandError(
        "--camera: give the camera (the autopilot is on a serial line, which "
        "carries no camera)");
  return "sitl://" + autopilot.host + ":" + std::to_string(autopilot.port);
}

nlohmann::json summary_of(const runtime::CompanionRunReport& r) {
  nlohmann::json flights = nlohmann::json::array();
  for (const auto& f : r.flights) {
    nlohmann::json j = {{"flight", f.number},         {"takeoff_s", f.takeoff_s},
                        {"outcome", f.outcome},       {"mission_s", f.mission_s},
                        {"search_s", f.search_s},     {"min_soc", f.min_soc},
                        {"approaches", f.approaches}, {"searched", f.searched}};
    if (f.touchdown_s >= 0.0) j["touchdown_s"] = f.touchdown_s;
    flights.push_back(std::move(j));
  }
  nlohmann::json j = {{"flown_s", r.flown_s},
                      {"wall_s", r.wall_s},
                      {"flights", flights},
                      {"final_state", r.final_state},
                      {"setpoints_sent", r.setpoints_sent},
                      {"commands_sent", r.commands_sent},
                      {"landing_targets_sent", r.landing_targets_sent},
                      {"heartbeats_heard", r.heartbeats_heard},
                      {"camera_frames", r.camera_frames},
                      {"camera_error", r.camera_error},
                      {"autopilot_texts", r.autopilot_texts},
                      {"rates_refused", r.rates_refused}};
  if (r.grounded_reason) j["grounded_reason"] = *r.grounded_reason;
  if (r.interrupted) j["interrupted"] = stop_signal_name();
  return j;
}

void run_vehicle(const VehicleOptions& o) {
  std::vector<std::string> overrides = o.overrides;
  if (!o.vehicle.empty()) overrides.push_back("vehicle=" + o.vehicle);
  auto site = sim::load_scenario(o.site, overrides);
  if (!site) throw CommandError(site.error().message);
  auto vehicle = runtime::load_vehicle_config(site->vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  auto mission =
      guidance::load_mission_file(site->mission_path, runtime::mission_context(*site, *vehicle));
  if (!mission) throw CommandError(mission.error().message);
  auto setup = runtime::prepare_companion(*vehicle, *site, *mission);
  if (!setup) throw CommandError(setup.error().message);
  auto address = mavlink::parse_link_address(o.mavlink);
  if (!address) throw CommandError("--mavlink: " + address.error().message);
  runtime::CompanionRunOptions ro;
  ro.autopilot = *address;
  const std::string camera_text = camera_source(o, *address);
  auto camera = runtime::open_camera_source(camera_text, vehicle->camera);
  if (!camera) throw CommandError(camera.error().message);
  if (!o.duration.empty()) {
    auto d = parse_duration(o.duration);
    if (!d) throw CommandError("--duration: " + d.error().message);
    ro.duration_s = d->seconds();
  } else if (site->duration) {
    ro.duration_s = site->duration->seconds();
  } else {
    throw CommandError(o.site + ": the file has no duration; give --duration");
  }
  if (o.flights < 0) throw CommandError("--flights: expected a number of flights >= 1");
  ro.max_flights = o.flights;
  if (!o.station.empty()) {
    if (o.station_token.empty())
      throw CommandError("--station: give the vehicle's token file with --station-token");
    auto token = station::Tokens::read_file(o.station_token);
    if (!token) throw CommandError(token.error().message);
    ro.station_url = o.station;
    ro.station_token = *token;
  } else if (!o.station_token.empty()) {
    throw CommandError("--station-token: give the station's URL with --station");
  }
  std::unique_ptr<RunDirectory> out;
  if (!o.out.empty()) {
    out = std::make_unique<RunDirectory>(o.out, o.force);
    out->write_scenario(site->effective_yaml);
    ro.storage_path = out->storage_path();
  }
  ro.on_event = [&](const autonomy::EventRecord& e) {
    if (out) out->event(e);
    if (!o.json)
      std::fprintf(stderr, "  %9.2f s  %-22s %s -> %s%s%s\n", e.t_s, e.event.c_str(),
                   e.from.c_str(), e.to.c_str(), e.detail.empty() ? "" : ": ", e.detail.c_str());
  };
  ro.hourly = [&](double flown_s, double wall_s, int flights) {
    if (out) out->resources(flown_s, wall_s, flights);
  };
  int written = 0;  // flights written to flights.csv
  ro.on_flight = [&](const autonomy::FlightRecord& f) {
    if (out) out->engine_flight(f);
    written = f.number;
  };
  ro.on_autopilot_text = [&](double t_s, const std::string& text) {
    if (!o.json) std::fprintf(stderr, "  %9.2f s  autopilot: %s\n", t_s, text.c_str());
  };
  ro.on_note = [&](double t_s, const std::string& text) {
    if (!o.json) std::fprintf(stderr, "  %9.2f s  companion: %s\n", t_s, text.c_str());
  };
  const StopSignals signals;
  ro.stop_requested = [] { return stop_signal() != 0; };
  if (!o.json)
    std::fprintf(stderr, "vehicle: %s beside the autopilot at %s (camera %s)\n",
                 vehicle->name.c_str(), o.mavlink.c_str(), camera_text.c_str());
  auto report = runtime::run_companion(std::move(setup).value(), std::move(camera).value(), ro);
  if (!report) throw RunFailed(report.error().message);
  const runtime::CompanionRunReport& r = *report;
  if (out) {
    for (const auto& f : r.flights)
      if (f.number > written) out->engine_flight(f);  // in the air at the end
    out->summary(summary_of(r).dump(2) + "\n");
  }
  if (o.json) {
    std::cout << summary_of(r).dump() << std::endl;
  } else {
    int on_pad = 0;
    for (const auto& f : r.flights) on_pad += f.outcome == "pad";
    std::printf(
        "%s: %s flown beside the autopilot in %.1f s; %zu flights (%d on the pad); ends %s\n",
        site->name.c_str(), format_duration(Duration::seconds(r.flown_s)).c_str(), r.wall_s,
        r.flights.size(), on_pad, r.final_state.c_str());
    std::printf(
        "  link: %llu setpoints and %llu commands sent, %llu heartbeats heard; camera: "
        "%llu frames\n",
        static_cast<unsigned long long>(r.setpoints_sent),
        static_cast<unsigned long long>(r.commands_sent),
        static_cast<unsigned long long>(r.heartbeats_heard),
        static_cast<unsigned long long>(r.camera_frames));
  }
  if (r.interrupted) throw ExitRequest(128 + stop_signal());
  if (r.final_state == "grounded")
    throw RunFailed("grounded: " + r.grounded_reason.value_or("no reason recorded"));
}

}  // namespace

void add_vehicle_command(CLI::App& app) {
  auto o = std::make_shared<VehicleOptions>();
  auto* s = app.add_subcommand(
      "vehicle",
      "Fly the onboard software on a companion computer beside a MAVLink autopilot (PX4 "
      "OFFBOARD): the autonomy engine, guidance, landing vision and storage here; the "
      "autopilot's estimator and position controller fly (docs/companion.md)");
  s->add_option("site", o->site,
                "Scenario file giving the site: its vehicle, mission, bundle, origin and "
                "surveyed pad (its world keys -- wind, faults, sensor noise -- are the "
                "simulator's and not read here)")
      ->required();
  s->add_option("--vehicle", o->vehicle,
                "Vehicle file in place of the site file's (its companion: section says how the "
                "autopilot is flown)");
  s->add_option("--mavlink", o->mavlink,
                "Where the autopilot is: udp://HOST:PORT (it listens there), udpin://HOST:PORT "
                "(it sends here) or serial:DEVICE:BAUD, e.g. serial:/dev/ttyUSB0:921600")
      ->required();
  s->add_option("--camera", o->camera,
                "The navigation camera: sitl://HOST:PORT (the simulator's channel), /dev/videoN "
                "(V4L2), a video file or an image sequence such as frames/%04d.png (default: "
                "sitl:// on the autopilot's host and port, as aerie sim --autopilot serves it)");
  s->add_option("--duration", o->duration,
                "How long to fly, on the autopilot's clock (default: the file's duration)");
  s->add_option("--flights", o->flights,
                "Stop after this many flights (on the pad, after the last charge)");
  s->add_option("--set", o->overrides, "Override a key of the site file: KEY=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--out", o->out,
                "Directory for summary.json, events.csv, flights.csv (the engine's view), "
                "resources.csv, scenario.yaml and engine.sqlite (refused when it holds files)");
  s->add_option("--station", o->station,
                "A landing station to check in with while on the pad, e.g. "
                "http://127.0.0.1:8620 (default: none)");
  s->add_option("--station-token", o->station_token,
                "The vehicle's token file of --station (its DATA/tokens/vehicle.token)");
  s->add_flag("--force", o->force, "Replace the run files a previous run left in --out");
  s->add_flag("--json", o->json, "Print the summary as one JSON object");
  s->callback([o] { run_vehicle(*o); });
}

}  // namespace aerie::cli
