#include "aerie/runtime/autonomy_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>

#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/ekf_state_source.hpp"
#include "aerie/runtime/flight_stack.hpp"
#include "aerie/runtime/fly.hpp"
#include "aerie/runtime/pad_relocalisation.hpp"
#include "aerie/runtime/payload_recorder.hpp"
#include "aerie/runtime/station_session.hpp"
#include "aerie/vision/landing_vision.hpp"
#include "aerie/vision/pose_buffer.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::runtime {

using autonomy::MasterState;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// The engine's commands, carried out on the simulated vehicle.
class SimVehicleIo final : public autonomy::VehicleCommands {
 public:
  SimVehicleIo(FlightStack& stack, sim::Simulator& sim, EkfStateSource& ekf,
               vision::LandingVision& vision, double ground_z_m)
      : stack_(stack), sim_(sim), ekf_(ekf), vision_(vision), ground_z_m_(ground_z_m) {}

  uint64_t fly(std::shared_ptr<const guidance::Trajectory> t, guidance::ElementType type,
               std::string label) override {
    if (!t || t->empty()) return 0;
    return stack_.sequencer().append(std::move(t), type, std::move(label));
  }
  void stop_trajectories() override { stack_.sequencer().clear(); }
  void arm_idle() override { stack_.arm_idle(); }
  void arm(Timestamp t) override { stack_.arm(t); }
  void disarm() override { stack_.disarm(); }
  void engage_emergency_controller(Timestamp t) override {
    stack_.sequencer().clear();
    stack_.controller().engage_emergency_landing(t, stack_.state(), ground_z_m_);
  }
  void reinitialise_estimator(const Vector3d& known_p_WB) override {
    ekf_.estimator().request_reinit(known_p_WB);
  }
  void set_navigation_sensors(bool on) override {
    if (on != nav_on_) sim_.set_navigation_sensors(on);
    nav_on_ = on;
  }
  void set_camera(bool on) override {
    if (on != camera_on_) sim_.set_camera(on);
    camera_on_ = on;
  }
  void reset_pad_filter() override { vision_.filter().reset(); }
  void set_payload(bool on) override {
    if (on != payload_on_) sim_.set_payload(on);
    payload_on_ = on;
  }
  [[nodiscard]] bool camera_on() const { return camera_on_; }

 private:
  FlightStack& stack_;
  sim::Simulator& sim_;
  EkfStateSource& ekf_;
  vision::LandingVision& vision_;
  double ground_z_m_;
  bool nav_on_ = true, camera_on_ = false, payload_on_ = false;
};

// Tells the simulator when each flight enters the phases faults can be aimed
// at (sim::FaultPhase): the master's states; the landing approach from the
// moment the pad is first seen (the vision in use); and the final descent
// read from the truth (B below 1 m above its rest height while landing).
class FaultPhases {
 public:
  void update(MasterState s, int flights, double height_m, sim::Simulator& sim) {
    if (s != last_) {
      if (s == MasterState::kTakeoff) sim.phase_started(sim::FaultPhase::kTakeoff, flights + 1);
      if (s == MasterState::kMission) sim.phase_started(sim::FaultPhase::kMission, flights);
      if (s == MasterState::kCharging) sim.phase_started(sim::FaultPhase::kCharging, flights);
      last_ = s;
    }
    if (s == MasterState::kLanding && height_m < kFinalDescentHeight_m && descended_ < flights) {
      descended_ = flights;
      sim.phase_started(sim::FaultPhase::kFinalDescent, flights);
    }
  }
  void pad_found(int flights, sim::Simulator& sim) {
    sim.phase_started(sim::FaultPhase::kApproach, flights);
  }

 private:
  static constexpr double kFinalDescentHeight_m = 1.0;  // "final descent below 1 m"
  MasterState last_ = MasterState::kIdle;
  int descended_ = 0;
};

// The run's counts: the scorer's, and those the events tell.
void tally(const RunScorer& scorer, AutonomyRunReport& report) {
  const RunTally t = scorer.tally();
  report.landed_on_pad = t.landed_on_pad;
  report.landed_off_pad = t.landed_off_pad;
  report.emergency_landings = t.emergency_landings;
  report.crashes = t.crashes;
  report.searches = t.searches;
  report.landing_error_2sigma_major_m = t.landing_error_2sigma_major_m;
  report.landing_error_2sigma_minor_m = t.landing_error_2sigma_minor_m;
  const auto mission_time = report.time_in_state_s.find("mission");
  if (mission_time != report.time_in_state_s.end() && report.sim_s > 0.0) {
    report.data_flight_fraction = mission_time->second / report.sim_s;
  }
}

// The simulator's starting point for a resumed run: at rest where the
// checkpoint left the vehicle, the clock and the wind's direction as they were.
std::optional<sim::SimRestart> restart_of(const std::optional<RunCheckpoint>& cp) {
  if (!cp) return std::nullopt;
  sim::SimRestart r;
  r.rest.p_WB = cp->p_WB;
  r.rest.q_WB = cp->q_WB;
  r.wind_direction_rad = cp->wind_direction_rad;
  r.stream_salt = static_cast<uint64_t>(cp->t.ns());
  return r;
}

// How often the vehicle checks in with the station while on the pad.
constexpr double kCheckInPeriod_s = 30.0;

bool on_the_ground(MasterState s) {
  return s == MasterState::kIdle || s == MasterState::kCharging || s == MasterState::kStandby ||
         s == MasterState::kGrounded || s == MasterState::kLandedAway || s == MasterState::kDone;
}

// The vehicle's report at a check-in. `health` says what keeps it from
// flying, if anything, in at most the 256 characters the station takes.
void fill_check_in(station::CheckIn& c, Timestamp t, const autonomy::Engine& engine,
                   const Vector3d& p_WB, const std::optional<msgs::BatteryStatus>& battery,
                   const GeographicLib::LocalCartesian& geodetic,
                   const std::optional<std::string>& grounded_reason) {
  const MasterState s = engine.state();
  c.t_s = t.seconds();
  c.state = std::string(autonomy::to_string(s));
  c.soc = std::clamp(engine.battery().soc(), 0.0, 1.0);
  c.voltage_v = battery ? std::clamp(battery->voltage_v, 0.0, 100.0) : 0.0;
  c.flights = engine.flight_count();
  geodetic.Reverse(p_WB.x(), p_WB.y(), p_WB.z(), c.lat_deg, c.lon_deg, c.alt_m);
  if (const auto e = engine.storage_error()) {
    c.health = "storage: " + *e;
  } else if (s == MasterState::kGrounded) {
    c.health = "grounded: " + grounded_reason.value_or("no reason recorded");
  } else {
    c.health = "ok";
  }
  if (c.health.size() > 256) {
    // Cut at a character's start: JSON must stay valid UTF-8.
    c.health.resize(256);
    while (!c.health.empty() && (static_cast<unsigned char>(c.health.back()) & 0xC0) == 0x80)
      c.health.pop_back();
    if (!c.health.empty() && static_cast<unsigned char>(c.health.back()) >= 0xC0)
      c.health.pop_back();
  }
  c.mission_name = engine.mission_name();
  c.mission_version = engine.mission_version();
  c.next_flight_s = engine.next_flight_s(t);
}

// What the station said, applied: the campaign gates takeoffs (no takeoff
// before the start, none while paused; the end ends the mission), and a
// mission that passed the vehicle's checks is flown from the next takeoff,
// also by an engine restarted after a reset (`config`).
void apply_station(StationSession& station, autonomy::Engine& engine,
                   autonomy::EngineConfig& config) {
  const auto& campaign = station.campaign();
  engine.set_paused(!campaign || *campaign == station::Campaign::kWaiting ||
                    *campaign == station::Campaign::kPaused);
  if (campaign && *campaign == station::Campaign::kEnded) engine.command_mission_end();
  if (auto m = station.take_mission()) {
    config.mission = m->mission;
    config.cyclic = m->cyclic;
    config.geofence = m->geofence;
    config.mission_name = m->name;
    config.mission_version = m->version;
    engine.set_mission(std::move(*m));
  }
}

}  // namespace

Result<AutonomyRunReport> run_autonomy(const VehicleConfig& vehicle, const sim::Scenario& scenario,
                                       const guidance::MissionSpec& mission,
                                       const AutonomyRunOptions& options) {
  auto planned = guidance::build_mission_trajectory(mission, vehicle.limits, vehicle.planner);
  if (!planned) {
    // A mission read from a file is named by the message with its line.
    return mission.source.empty()
               ? Error{"mission " + mission.name + ": " + planned.error().message}
               : planned.error();
  }
  auto bundle = vision::load_bundle_file(scenario.bundle_path);
  if (!bundle) return bundle.error();

  const auto wall_start = std::chrono::steady_clock::now();
  const std::optional<RunCheckpoint>& resume = options.resume;
  Scheduler scheduler(resume ? resume->t : Timestamp{});
  sim::Scenario world = scenario;
  if (resume) world.initial_soc = resume->soc;
  sim::Simulator sim(vehicle.sim, world, scheduler, {}, restart_of(resume));
  sim.attach_camera(vehicle.camera, *bundle);
  const estimation::Site site = site_of(scenario, vehicle.sim.model);
  EkfStateSource ekf(sim, vehicle.estimator, site);
  FlightStack stack(vehicle, sim, scheduler, ekf);
  vision::LandingVision vision(vehicle.camera, *bundle, vehicle.vision);
  vision::PoseBuffer poses;

  // The station as surveyed: B at rest on the pad centre, the landing point.
  const Vector3d home = *site.home_p_WB;
  const double rest_height = home.z();  // the pad surface is W's z = 0
  autonomy::EngineConfig config;
  config.params = vehicle.autonomy;
  config.planner = {vehicle.limits, vehicle.planner};
  config.mission = std::make_shared<const guidance::Trajectory>(std::move(planned).value());
  config.cyclic = mission.repeat == guidance::Repeat::kCyclic;
  if (!mission.geofence.empty()) {
    config.geofence = std::make_shared<const guidance::Geofence>(mission.geofence);
  }
  config.mission_name = mission.name;
  config.surveyed_home_p_WB = home;
  config.surveyed_pad = {Vector3d(scenario.pad.x_m, scenario.pad.y_m, 0.0), scenario.pad.yaw_rad};
  config.rest_height_m = rest_height;
  config.q_BC = vehicle.camera.T_BC.q;
  config.max_flights = options.max_flights;

  std::unique_ptr<autonomy::Storage> storage;
  std::string storage_path = options.storage_path;
  if (storage_path.empty()) {
    storage_path = (std::filesystem::temp_directory_path() /
                    ("aerie_engine_" + std::to_string(::getpid()) + ".sqlite"))
                       .string();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(storage_path + suffix);
  }
  auto opened = autonomy::Storage::open(storage_path, vehicle.autonomy.storage_max_events);
  if (!opened) return opened.error();
  storage = std::move(opened).value();
  auto created = autonomy::Engine::create(config, storage.get());
  if (!created) return created.error();
  std::unique_ptr<autonomy::Engine> engine = std::move(created).value();

  // The payload: captures while the engine has it on, into the onboard store.
  const bool keep_payload = !options.payload_dir.empty();
  const std::string payload_dir = keep_payload ? options.payload_dir : storage_path + ".captures";
  if (!keep_payload) std::filesystem::remove_all(payload_dir);
  std::unique_ptr<payload::CaptureStore> captures;
  auto open_captures = [&]() -> Status {
    captures.reset();
    auto s = payload::CaptureStore::open(
        payload_dir, storage_path,
        scenario.payload_store_quota_bytes.value_or(vehicle.payload->store_quota_bytes));
    if (!s) return s.error();
    captures = std::move(s).value();
    return {};
  };
  if (scenario.payload_store_quota_bytes && !vehicle.payload)
    return Error{"scenario " + scenario.name + ": payload.store_quota_mb is given, but vehicle " +
                 vehicle.name + " has no payload"};
  if (vehicle.payload) {
    if (Status st = open_captures(); !st) return st.error();
    sim.attach_payload(vehicle.payload->camera);
  }
  PayloadRecorder recorder(site);

  // The landing station: the link, up while the vehicle rests on the pad,
  // and the operator's scripted actions.
  std::unique_ptr<StationSession> station;
  std::unique_ptr<OperatorScript> operator_script;
  if (!options.station_url.empty()) {
    auto client = station::StationClient::create(options.station_url, options.station_token, 2.0);
    if (!client) return client.error();
    station = std::make_unique<StationSession>(
        std::make_unique<StationLink>(std::move(client).value(), scenario.link_mbps,
                                      1.0 / kGuidanceRateHz),
        vehicle, kCheckInPeriod_s, 0, mission_context(scenario, vehicle));
  }
  if (!scenario.operator_actions.empty()) {
    if (!station || options.station_operator_token.empty())
      return Error{"scenario " + scenario.name +
                   ": its operator: timeline needs a landing station and its operator's token"};
    auto client =
        station::StationClient::create(options.station_url, options.station_operator_token, 2.0);
    if (!client) return client.error();
    operator_script = std::make_unique<OperatorScript>(
        scenario.operator_actions, std::move(client).value(), resume ? resume->t : Timestamp{});
  }
  const GeographicLib::LocalCartesian geodetic(site.lat_deg, site.lon_deg, site.alt_m);
  Vector2d touchdown_est_P = Vector2d::Zero();  // the vehicle's own view

  SimVehicleIo io(stack, sim, ekf, vision, home.z());
  AutonomyRunReport report;
  autonomy::VehicleInputs in;
  std::deque<Timestamp> frame_times;
  std::optional<msgs::BatteryStatus> battery;
  std::optional<msgs::ChargerStatus> charger;
  std::optional<msgs::RpmSample> rpm;
  MasterState last_state = engine->state();
  RunScorer scorer = resume ? RunScorer(scenario.pad, resume->tally, resume->touchdowns_P)
                            : RunScorer(scenario.pad);
  if (resume) {
    report.flights_before = resume->last_flight;
    report.time_in_state_s = resume->time_in_state_s;
    report.charge_failures = resume->charge_failures;
    report.aborted_approaches = resume->aborted_approaches;
  }
  FaultPhases phases;
  // What the engines of the run logged, as they log it, counted here (a
  // long run need not keep them all in memory).
  auto pass_events = [&] {
    for (autonomy::EventRecord& e : engine->take_events()) {
      if (e.event == "pad_found") phases.pad_found(engine->flight_count(), sim);
      if (e.event == "charging_failed" || e.event == "charge_retries_exhausted")
        ++report.charge_failures;
      if (e.event == "approach_aborted") ++report.aborted_approaches;
      if (e.to == "grounded" && e.from != "grounded")
        report.grounded_reason = e.detail.empty() ? e.event : e.detail;
      if (options.on_event) options.on_event(e);
      if (options.keep_events) report.events.push_back(std::move(e));
    }
  };
  // Flights end at their touchdown and are scored then; a flight whose
  // engine was restarted in the air continues under the new one.
  std::optional<autonomy::FlightRecord> continued;  // cut by a restart in the air
  int last_scored = resume ? resume->last_flight : 0;
  auto end_flight = [&](const autonomy::FlightRecord& rec, bool crashed) {
    const autonomy::FlightRecord f =
        continued && continued->number == rec.number ? merge(*continued, rec) : rec;
    continued.reset();
    const ScoredFlight sf = scorer.score(f, crashed);
    scorer.count(sf);
    if (station) {
      station::FlightReport r;
      r.number = f.number;
      r.takeoff_s = f.takeoff_s;
      r.touchdown_s = f.touchdown_s;
      r.outcome = sf.outcome;
      r.x_m = touchdown_est_P.x();
      r.y_m = touchdown_est_P.y();
      r.mission_name = f.mission_name;
      r.mission_version = f.mission_version;
      station->report_flight(r);
    }
    report.flights.push_back(sf);
    last_scored = f.number;
    if (options.on_flight) options.on_flight(sf);
  };
  // The scenario's on-board computer resets (by index in the simulator's
  // timeline, which knows the liftoffs they may count from).
  std::vector<bool> reset_done(sim.faults().faults().size(), false);
  for (size_t i = 0; resume && i < reset_done.size(); ++i)
    reset_done[i] = sim.faults().faults()[i].start_s() < resume->t.seconds();
  // Checkpoints: at every flight's end once at rest, and every interval on the ground.
  int checkpointed_flight = last_scored;
  double checkpoint_due_s = resume ? resume->t.seconds() + options.checkpoint_interval_s : 0.0;
  auto checkpoint = [&](Timestamp t) {
    RunCheckpoint cp;
    cp.t = t;
    cp.soc = sim.battery().state_of_charge();
    cp.p_WB = sim.state().p_WB;
    cp.q_WB = sim.state().q_WB;
    cp.wind_direction_rad = sim.wind_direction_rad();
    cp.last_flight = last_scored;
    cp.tally = scorer.tally();
    cp.touchdowns_P = scorer.touchdowns_P();
    cp.time_in_state_s = report.time_in_state_s;
    cp.charge_failures = report.charge_failures;
    cp.aborted_approaches = report.aborted_approaches;
    const std::string note = options.checkpoint_note ? options.checkpoint_note(cp) : "";
    if (Status st = storage->snapshot(options.checkpoint_path, note); !st)
      report.checkpoint_error = st.error().message;
    checkpointed_flight = last_scored;
    checkpoint_due_s = t.seconds() + options.checkpoint_interval_s;
  };
  auto checkpoint_now = [&](MasterState s, Timestamp t) {
    if (options.checkpoint_path.empty() || !on_the_ground(s) || !sim.resting() || sim.crash())
      return false;
    return last_scored > checkpointed_flight || t.seconds() >= checkpoint_due_s;
  };
  double last_progress = 0.0;
  std::optional<double> terminal_since;
  const double end_s = options.duration_s;

  // Vehicle poses for the camera's latency compensation.
  scheduler.add("poses", Duration::period_of(50.0), [&](Timestamp t) {
    if (!io.camera_on()) return;
    const msgs::StateEstimate e = stack.state();
    poses.add(t, geometry::Pose{e.q_WB, e.p_WB});
  });
  // The landing vision: every frame delivered, while the camera is on.
  scheduler.add("vision", Duration::period_of(kGuidanceRateHz), [&](Timestamp t) {
    for (const auto& frame : sim.take_camera(t)) {
      const std::optional<geometry::Pose> T_WB = poses.at(frame.t);
      const vision::FrameResult r = vision.process(frame.image, frame.t, T_WB);
      // §4.2: the pad in view re-localises the vehicle against its survey.
      if (r.measurement && T_WB)
        relocalise_on_pad(ekf.estimator(), vision.filter(), config.surveyed_pad.p_WP, *T_WB,
                          *r.measurement);
      frame_times.push_back(frame.t);
      if (!r.detections.empty()) in.last_tag_seen = frame.t;
    }
    while (!frame_times.empty() && (t - frame_times.front()).seconds() > 2.0)
      frame_times.pop_front();
  });

  // Captures are tagged as they arrive (the camera's task runs just before).
  if (vehicle.payload) {
    scheduler.add("payload", Duration::period_of(kGuidanceRateHz), [&](Timestamp t) {
      for (const msgs::ThermalImage& img : sim.take_thermal(t)) {
        if (report.payload_error || !captures) continue;
        if (Status st = recorder.record(*captures, img, ekf.estimate(t), engine->flight_count());
            !st)
          report.payload_error = st.error().message;
      }
    });
  }

  // The station: downlink and check-ins while on the pad (after the pilot).
  auto note = [&](const StationNote& n) {
    const std::string st(autonomy::to_string(engine->state()));
    autonomy::EventRecord e{n.t_s, n.event, st, st, n.detail};
    if (options.on_event) options.on_event(e);
    if (options.keep_events) report.events.push_back(std::move(e));
  };
  auto station_step = [&](Timestamp t) {
    if (operator_script) {
      operator_script->step(t);
      for (const StationNote& n : operator_script->take_notes()) note(n);
    }
    const MasterState s = engine->state();
    const Vector3d d = in.state.p_WB - home;
    const bool on_pad =
        sim.resting() && on_the_ground(s) && d.head<2>().norm() < 0.5 * scenario.pad.size_m + 0.5;
    const bool up = on_pad && !sim.faults().active(sim::FaultType::kLinkDown, t) &&
                    !sim.faults().active(sim::FaultType::kStationDown, t);
    station->step(t, up, captures.get(), [&](station::CheckIn& c) {
      fill_check_in(c, t, *engine, in.state.p_WB, battery, geodetic, report.grounded_reason);
    });
    for (const StationNote& n : station->take_notes()) note(n);
    apply_station(*station, *engine, config);
  };
  if (station) scheduler.add("station", Duration::period_of(kGuidanceRateHz), station_step);

  stack.set_pilot([&](Timestamp t) {
    for (auto& b : sim.take_battery(t)) battery = b;
    for (auto& c : sim.take_charger(t)) charger = c;
    for (auto& r : sim.take_rpm(t)) rpm = r;
    in.t = t;
    in.state = ekf.estimate(t);
    in.health = ekf.estimator().health();
    in.reference = stack.reference();
    const auto* cur = stack.sequencer().current();
    in.playing = cur ? std::optional<uint64_t>(cur->id) : std::nullopt;
    in.armed = stack.controller().armed();
    in.motors_idle = stack.controller().idle();
    in.emergency_controller = stack.controller().emergency();
    in.thrust_mps2 = stack.controller().rate_setpoint().thrust_mps2;
    in.hover_thrust_mps2 = stack.controller().hover_thrust();
    in.camera_on = io.camera_on();
    in.camera_rate_hz = static_cast<double>(frame_times.size()) / 2.0;
    in.pad = &vision.filter();
    in.battery = battery;
    in.charger = charger;
    in.rpm = rpm;

    bool reset = false;
    for (size_t i = 0; i < reset_done.size(); ++i) {
      const sim::Fault& f = sim.faults().faults()[i];
      if (f.type == sim::FaultType::kComputerReset && !reset_done[i] &&
          t.seconds() >= f.start_s()) {
        reset_done[i] = true;
        reset = true;
      }
    }
    // A full disk: the storage takes no writes while the fault lasts.
    storage->simulate_full_disk(sim.faults().active(sim::FaultType::kStorageFull, t) != nullptr);
    if (reset) {
      // A software reset: the engine's memory is gone, the storage is not.
      pass_events();
      if (!engine->flights().empty() && engine->flights().back().number > last_scored)
        continued = engine->flights().back();
      engine.reset();
      auto again = autonomy::Engine::create(config, storage.get());
      if (!again) {
        report.storage_error = again.error().message;
        scheduler.request_stop();
        return;
      }
      engine = std::move(again).value();
      // The payload process restarts too: its store recovers from the disk,
      // and the link asks the station where its transfer stood.
      if (captures) {
        if (Status st = open_captures(); !st) report.payload_error = st.error().message;
      }
      if (station) {
        station->reset();
        apply_station(*station, *engine, config);
      }
    }
    engine->step(in, io);
    pass_events();
    const MasterState s = engine->state();
    phases.update(s, engine->flight_count(), sim.state().p_WB.z() - rest_height, sim);
    if (autonomy::MasterStateMachine::airborne(s)) {
      scorer.track(engine->flight_count() + (s == MasterState::kTakeoff ? 1 : 0), sim.state().p_WB);
    }
    report.time_in_state_s[std::string(autonomy::to_string(s))] += 1.0 / kGuidanceRateHz;
    const bool down = s == MasterState::kCharging || s == MasterState::kLandedAway;
    if (s != last_state && down && !engine->flights().empty()) {
      // A touchdown: score where the vehicle really is, in the pad frame.
      const autonomy::FlightRecord& f = engine->flights().back();
      scorer.touchdown(f.number, sim.state().p_WB, sim.gps().drift().head<2>().norm());
      touchdown_est_P = Eigen::Rotation2Dd(-config.surveyed_pad.yaw) *
                        (in.state.p_WB.head<2>() - config.surveyed_pad.p_WP.head<2>());
      if (f.number > last_scored && f.touchdown_s >= 0.0) end_flight(f, false);
    }
    last_state = s;
    if (checkpoint_now(s, t)) checkpoint(t);
    if (options.stop_requested && options.stop_requested()) {
      report.interrupted = true;
      scheduler.request_stop();
    }
    if (options.progress && t.seconds() - last_progress >= 60.0) {
      last_progress = t.seconds();
      options.progress(t.seconds(), engine->flight_count());
    }
    const bool terminal =
        s == MasterState::kDone || s == MasterState::kGrounded || s == MasterState::kLandedAway;
    // A flight in the air at the end is flown to its end, not cut.
    const bool airborne = autonomy::MasterStateMachine::airborne(s);
    const bool over =
        t.seconds() >= end_s && (!airborne || t.seconds() >= end_s + options.finish_flight_s);
    // A terminal state ends the run once the vehicle is at rest (a touchdown
    // misjudged in the air must still fall and be scored).
    if (terminal && !terminal_since) terminal_since = t.seconds();
    const bool settled = terminal && (sim.resting() || t.seconds() - *terminal_since > 60.0);
    if (sim.crash() || settled || over) scheduler.request_stop();
  });
  scheduler.run_until(Timestamp::from_seconds(end_s + options.finish_flight_s + 1.0));

  // The station hears of the state the run ended in.
  if (station && !sim.crash()) {
    station->check_in_next_step();
    station_step(scheduler.now());
  }
  report.sim_s = scheduler.now().seconds();
  report.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  pass_events();
  // The flight in the air when the run ended (a crash, or the end of time).
  if (!engine->flights().empty() && engine->flights().back().number > last_scored) {
    end_flight(engine->last_flight(), sim.crash().has_value());
  } else if (continued) {
    end_flight(*continued, sim.crash().has_value());
  }
  // The end of a run on the ground is a checkpoint too: a longer --duration
  // resumes from exactly there.
  if (!options.checkpoint_path.empty() && on_the_ground(engine->state()) && sim.resting() &&
      !sim.crash())
    checkpoint(scheduler.now());
  tally(scorer, report);
  if (sim.crash()) {
    report.crash_reason = sim.crash()->reason;
    report.crashes = 1;  // also when it came after a touchdown (a tip-over)
  }
  report.final_state = std::string(autonomy::to_string(engine->state()));
  report.engine_flight_count = engine->flight_count();
  if (engine->state() != MasterState::kGrounded) report.grounded_reason.reset();
  if (!report.storage_error) report.storage_error = engine->storage_error();
  if (station) {
    const StationLink& link = station->link();
    report.downlinked = link.tally().downlinked;
    report.downlinked_bytes = link.tally().downlinked_bytes;
    report.downlink_s = link.tally().downlink_s;
    report.link_interruptions = link.tally().interruptions;
    report.link_error = link.last_error();
  }
  report.final_soc = sim.battery().state_of_charge();
  report.on_pad = sim.resting() && !sim.crash() && scenario.pad.contains(sim.state().p_WB);
  if (captures) {
    if (auto lost = captures->lost(); lost) report.data_lost = *lost;
    report.captures = captures->count();
    report.capture_bytes = captures->total_bytes();
    report.captures_refused = captures->refused();
    captures.reset();
  }
  if (!keep_payload) std::filesystem::remove_all(payload_dir);
  if (options.storage_path.empty()) {
    storage.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(storage_path + suffix);
  }
  return report;
}

}  // namespace aerie::runtime
