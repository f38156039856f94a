#include "aerie/runtime/autonomy_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "aerie/runtime/onboard.hpp"
#include "aerie/runtime/run_stop.hpp"
#include "aerie/runtime/sitl_site.hpp"
#include "aerie/runtime/truth_state_source.hpp"
#include "run_view.hpp"

namespace aerie::runtime {

using autonomy::MasterState;
using Eigen::Vector3d;

namespace {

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

bool on_the_ground(MasterState s) {
  return s == MasterState::kIdle || s == MasterState::kCharging || s == MasterState::kStandby ||
         s == MasterState::kGrounded || s == MasterState::kLandedAway || s == MasterState::kDone;
}

// One `aerie sim` run: the world (the simulator, its faults, the operator),
// the vehicle's onboard software behind the vehicle boundary, and the
// scoring and stopping rule that read the truth. Built in the order the
// scheduler must run the tasks (the simulator's, the flight stack's, the
// onboard ones, the station's), then run.
class SitlRun {
 public:
  SitlRun(const VehicleConfig& vehicle, const sim::Scenario& scenario,
          const AutonomyRunOptions& options)
      : vehicle_(vehicle),
        scenario_(scenario),
        options_(options),
        scheduler_(options.resume ? options.resume->t : Timestamp{}),
        stop_({options.duration_s, options.finish_flight_s}),
        scorer_(options.resume
                    ? RunScorer(scenario.pad, options.resume->tally, options.resume->touchdowns_P)
                    : RunScorer(scenario.pad)) {}
  ~SitlRun() { remove_temporary_files(); }
  SitlRun(const SitlRun&) = delete;
  SitlRun& operator=(const SitlRun&) = delete;

  [[nodiscard]] Status build(const guidance::MissionSpec& mission, guidance::Trajectory planned,
                             const vision::TagBundle& bundle);
  [[nodiscard]] AutonomyRunReport run();

 private:
  [[nodiscard]] Status add_onboard(const guidance::MissionSpec& mission,
                                   guidance::Trajectory planned, const vision::TagBundle& bundle);
  [[nodiscard]] Status add_station();
  void add_world_tasks();
  void add_observer(const vision::TagBundle& bundle);
  void tick(Timestamp t);
  void computer_faults(Timestamp t);
  void score(MasterState s);
  void pass_events();
  void note(const StationNote& n);
  void station_tick(Timestamp t);
  void end_flight(const autonomy::FlightRecord& rec, bool crashed);
  [[nodiscard]] bool checkpoint_due(MasterState s, Timestamp t) const;
  void checkpoint(Timestamp t);
  void finish();
  void remove_temporary_files();

  const std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  const VehicleConfig& vehicle_;
  const sim::Scenario& scenario_;
  const AutonomyRunOptions& options_;
  Scheduler scheduler_;
  std::unique_ptr<sim::Simulator> sim_;
  estimation::Site site_;
  std::string storage_path_, payload_dir_;
  std::unique_ptr<Onboard> onboard_;
  std::unique_ptr<OperatorScript> operator_;
  RunStopRule stop_;
  RunScorer scorer_;
  FaultPhases phases_;
  AutonomyRunReport report_;

  MasterState last_state_ = MasterState::kIdle;
  Vector3d touchdown_p_WB_ = Vector3d::Zero();  // the vehicle's own view
  // Flights end at their touchdown and are scored then; a flight whose
  // engine was restarted in the air continues under the new one.
  std::optional<autonomy::FlightRecord> continued_;  // cut by a restart in the air
  int last_scored_ = 0;
  // The scenario's on-board computer resets (by index in the simulator's
  // timeline, which knows the liftoffs they may count from).
  std::vector<bool> reset_done_;
  int checkpointed_flight_ = 0;
  double checkpoint_due_s_ = 0.0;
  double last_progress_s_ = 0.0;
  double next_sample_s_ = 0.0;
  double last_sample_s_ = -1.0;
  Timestamp last_gps_;  // the last fix the observer was shown
};

Status SitlRun::build(const guidance::MissionSpec& mission, guidance::Trajectory planned,
                      const vision::TagBundle& bundle) {
  const std::optional<RunCheckpoint>& resume = options_.resume;
  sim::Scenario world = scenario_;
  if (resume) world.initial_soc = resume->soc;
  sim_ = std::make_unique<sim::Simulator>(vehicle_.sim, world, scheduler_, sim::SimTiming{},
                                          restart_of(resume));
  sim_->attach_camera(vehicle_.camera, bundle);
  site_ = site_of(scenario_, vehicle_.sim.model);
  if (Status st = add_onboard(mission, std::move(planned), bundle); !st) return st;
  if (vehicle_.payload) sim_->attach_payload(vehicle_.payload->camera);
  onboard_->start(scheduler_);
  if (Status st = add_station(); !st) return st;
  add_world_tasks();
  add_observer(bundle);

  if (resume) {
    report_.flights_before = resume->last_flight;
    report_.time_in_state_s = resume->time_in_state_s;
    report_.charge_failures = resume->charge_failures;
    report_.aborted_approaches = resume->aborted_approaches;
    last_scored_ = resume->last_flight;
    checkpoint_due_s_ = resume->t.seconds() + options_.checkpoint_interval_s;
  }
  checkpointed_flight_ = last_scored_;
  last_state_ = onboard_->engine().state();
  reset_done_.assign(sim_->faults().faults().size(), false);
  for (size_t i = 0; resume && i < reset_done_.size(); ++i)
    reset_done_[i] = sim_->faults().faults()[i].start_s() < resume->t.seconds();
  return {};
}

// The onboard software, on the simulated vehicle: its storage (a fresh
// temporary file when none is kept) and its capture store.
Status SitlRun::add_onboard(const guidance::MissionSpec& mission, guidance::Trajectory planned,
                            const vision::TagBundle& bundle) {
  storage_path_ = options_.storage_path;
  if (storage_path_.empty()) {
    storage_path_ = (std::filesystem::temp_directory_path() /
                     ("aerie_engine_" + std::to_string(::getpid()) + ".sqlite"))
                        .string();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(storage_path_ + suffix);
  }
  payload_dir_ = options_.payload_dir.empty() ? storage_path_ + ".captures" : options_.payload_dir;
  if (options_.payload_dir.empty()) std::filesystem::remove_all(payload_dir_);
  if (scenario_.payload_store_quota_bytes && !vehicle_.payload)
    return Error{"scenario " + scenario_.name + ": payload.store_quota_mb is given, but vehicle " +
                 vehicle_.name + " has no payload"};
  OnboardStorage where{storage_path_, payload_dir_, 0};
  if (vehicle_.payload)
    where.payload_quota_bytes =
        scenario_.payload_store_quota_bytes.value_or(vehicle_.payload->store_quota_bytes);
  autonomy::EngineConfig engine = engine_config_for(
      vehicle_, scenario_, mission, std::move(planned), site_, options_.max_flights);
  // `navigation: truth`: the truth and the true (surveyed) pad are flown on.
  GivenNavigation given;
  if (scenario_.navigation == sim::Navigation::kTruth) {
    given.state = [this](Timestamp t) { return true_state(*sim_, t); };
    given.p_WP = engine.surveyed_pad.p_WP;
    given.yaw_WP = engine.surveyed_pad.yaw;
  }
  auto onboard = Onboard::create(vehicle_, *sim_, scheduler_,
                                 estimator_params_for(scenario_, vehicle_.estimator), site_, bundle,
                                 std::move(engine), where, {}, std::move(given));
  if (!onboard) return onboard.error();
  onboard_ = std::move(onboard).value();
  onboard_->stack().set_pilot([this](Timestamp t) { tick(t); });
  return {};
}

// The landing station: the vehicle's link, and the operator's scripted actions.
Status SitlRun::add_station() {
  if (!options_.station_url.empty()) {
    auto client = station::StationClient::create(options_.station_url, options_.station_token, 2.0);
    if (!client) return client.error();
    onboard_->attach_station(std::make_unique<StationSession>(
        std::make_unique<StationLink>(std::move(client).value(), scenario_.link_mbps,
                                      1.0 / kGuidanceRateHz),
        vehicle_, kStationCheckInPeriod_s, 0, mission_context(scenario_, vehicle_)));
  }
  if (!scenario_.operator_actions.empty()) {
    if (!onboard_->station() || options_.station_operator_token.empty())
      return Error{"scenario " + scenario_.name +
                   ": its operator: timeline needs a landing station and its operator's token"};
    auto client =
        station::StationClient::create(options_.station_url, options_.station_operator_token, 2.0);
    if (!client) return client.error();
    operator_ =
        std::make_unique<OperatorScript>(scenario_.operator_actions, std::move(client).value(),
                                         options_.resume ? options_.resume->t : Timestamp{});
  }
  return {};
}

// The observer is shown the run's layout, and then every frame the vision
// processes.
void SitlRun::add_observer(const vision::TagBundle& bundle) {
  RunObserver* observer = options_.observer;
  if (!observer) return;
  observer->setup(detail::setup_of(scenario_, vehicle_, bundle, *onboard_, site_));
  onboard_->observe_frames(
      [this, observer](const msgs::CameraFrame& f, const vision::FrameResult& r) {
        const bool landing = onboard_->engine().state() == MasterState::kLanding;
        observer->frame(
            RunFrame{f.t, f.image, detail::tags_in_raw_image(onboard_->vision(), r), landing});
      });
}

// The station: downlink and check-ins while on the pad (after the pilot).
void SitlRun::add_world_tasks() {
  if (onboard_->station())
    scheduler_.add("station", Duration::period_of(kGuidanceRateHz),
                   [this](Timestamp t) { station_tick(t); });
}

// The link is up while B rests on the pad with its contacts, unless a
// fault takes it or the station down.
void SitlRun::station_tick(Timestamp t) {
  if (operator_) {
    operator_->step(t);
    for (const StationNote& n : operator_->take_notes()) note(n);
  }
  const MasterState s = onboard_->engine().state();
  const Vector3d d = onboard_->inputs().state.p_WB - site_.home_p_WB.value();
  const bool on_pad =
      sim_->resting() && on_the_ground(s) && d.head<2>().norm() < 0.5 * scenario_.pad.size_m + 0.5;
  const bool up = on_pad && !sim_->faults().active(sim::FaultType::kLinkDown, t) &&
                  !sim_->faults().active(sim::FaultType::kStationDown, t);
  onboard_->station_step(t, up, [this](const StationNote& n) { note(n); });
}

// A station's note, logged as an event in the engine's state.
void SitlRun::note(const StationNote& n) {
  const std::string st(autonomy::to_string(onboard_->engine().state()));
  autonomy::EventRecord e{n.t_s, n.event, st, st, n.detail};
  if (options_.on_event) options_.on_event(e);
  if (options_.observer) options_.observer->event(e);
  if (options_.keep_events) report_.events.push_back(std::move(e));
}

// What the engines of the run logged, as they log it, counted here (a long
// run need not keep them all in memory).
void SitlRun::pass_events() {
  for (autonomy::EventRecord& e : onboard_->take_events()) {
    if (e.event == "pad_found") phases_.pad_found(onboard_->engine().flight_count(), *sim_);
    if (e.event == "charging_failed" || e.event == "charge_retries_exhausted")
      ++report_.charge_failures;
    if (e.event == "approach_aborted") ++report_.aborted_approaches;
    if (options_.on_event) options_.on_event(e);
    if (options_.observer) options_.observer->event(e);
    if (options_.keep_events) report_.events.push_back(std::move(e));
  }
}

// The engine's tick (the flight stack's guidance group): the onboard
// software's inputs, the world's faults on its computer, the engine, then
// the scoring and the stopping rule.
void SitlRun::tick(Timestamp t) {
  onboard_->read_inputs(t);
  computer_faults(t);
  if (!onboard_->running()) return;  // its storage would not restart it
  onboard_->step_engine();
  pass_events();
  const MasterState s = onboard_->engine().state();
  score(s);
  last_state_ = s;
  if (options_.observer) options_.observer->tick(detail::tick_of(t, *sim_, *onboard_, last_gps_));
  if (checkpoint_due(s, t)) checkpoint(t);
  if (options_.stop_requested && options_.stop_requested()) {
    report_.interrupted = true;
    scheduler_.request_stop();
  }
  if (options_.on_sample && t.seconds() >= next_sample_s_) {
    const double period = options_.sample_period_s;
    next_sample_s_ = (std::floor(t.seconds() / period) + 1.0) * period;
    last_sample_s_ = t.seconds();
    options_.on_sample(RunSample{t.seconds(), sim_->battery().state_of_charge(),
                                 sim_->battery().terminal_voltage(), autonomy::to_string(s)});
  }
  if (options_.progress && t.seconds() - last_progress_s_ >= 60.0) {
    last_progress_s_ = t.seconds();
    options_.progress(t.seconds(), onboard_->engine().flight_count());
  }
  if (stop_.update(t, s, sim_->resting(), sim_->crash().has_value()) != RunStop::kGoOn)
    scheduler_.request_stop();
}

// The scenario's resets of the onboard computer, and its full disk.
void SitlRun::computer_faults(Timestamp t) {
  bool reset = false;
  for (size_t i = 0; i < reset_done_.size(); ++i) {
    const sim::Fault& f = sim_->faults().faults()[i];
    if (f.type == sim::FaultType::kComputerReset && !reset_done_[i] && t.seconds() >= f.start_s()) {
      reset_done_[i] = true;
      reset = true;
    }
  }
  // A full disk: the storage takes no writes while the fault lasts.
  onboard_->storage().simulate_full_disk(sim_->faults().active(sim::FaultType::kStorageFull, t) !=
                                         nullptr);
  if (!reset) return;
  pass_events();
  const auto& flights = onboard_->engine().flights();
  if (!flights.empty() && flights.back().number > last_scored_) continued_ = flights.back();
  if (Status st = onboard_->restart_computer(); !st) {
    report_.storage_error = st.error().message;
    scheduler_.request_stop();
  }
}

// Where the vehicle really is, for the scoring (truth), and the faults'
// phases; at a touchdown the flight is scored.
void SitlRun::score(MasterState s) {
  const autonomy::Engine& engine = onboard_->engine();
  const sim::BodyState& truth = sim_->state();
  phases_.update(s, engine.flight_count(), truth.p_WB.z() - site_.home_p_WB->z(), *sim_);
  if (autonomy::MasterStateMachine::airborne(s))
    scorer_.track(engine.flight_count() + (s == MasterState::kTakeoff ? 1 : 0), truth.p_WB);
  report_.time_in_state_s[std::string(autonomy::to_string(s))] += 1.0 / kGuidanceRateHz;
  const bool down = s == MasterState::kCharging || s == MasterState::kLandedAway;
  if (s == last_state_ || !down || engine.flights().empty()) return;
  // A touchdown: score where the vehicle really is, in the pad frame.
  const autonomy::FlightRecord& f = engine.flights().back();
  scorer_.touchdown(f.number, truth.p_WB, sim_->gps().drift().head<2>().norm());
  touchdown_p_WB_ = onboard_->inputs().state.p_WB;
  if (f.number > last_scored_ && f.touchdown_s >= 0.0) end_flight(f, false);
}

// A flight has ended: scored, reported to the station, passed on.
void SitlRun::end_flight(const autonomy::FlightRecord& rec, bool crashed) {
  const autonomy::FlightRecord f =
      continued_ && continued_->number == rec.number ? merge(*continued_, rec) : rec;
  continued_.reset();
  const ScoredFlight sf = scorer_.score(f, crashed);
  scorer_.count(sf);
  if (StationSession* station = onboard_->station())
    station->report_flight(f, sf.outcome, touchdown_p_WB_, onboard_->engine_config().surveyed_pad);
  report_.flights.push_back(sf);
  last_scored_ = f.number;
  if (options_.on_flight) options_.on_flight(sf);
}

// Checkpoints: at every flight's end once at rest, and every interval on the ground.
bool SitlRun::checkpoint_due(MasterState s, Timestamp t) const {
  if (options_.checkpoint_path.empty() || !on_the_ground(s) || !sim_->resting() || sim_->crash())
    return false;
  return last_scored_ > checkpointed_flight_ || t.seconds() >= checkpoint_due_s_;
}

void SitlRun::checkpoint(Timestamp t) {
  RunCheckpoint cp;
  cp.t = t;
  cp.soc = sim_->battery().state_of_charge();
  cp.p_WB = sim_->state().p_WB;
  cp.q_WB = sim_->state().q_WB;
  cp.wind_direction_rad = sim_->wind_direction_rad();
  cp.last_flight = last_scored_;
  cp.tally = scorer_.tally();
  cp.touchdowns_P = scorer_.touchdowns_P();
  cp.time_in_state_s = report_.time_in_state_s;
  cp.charge_failures = report_.charge_failures;
  cp.aborted_approaches = report_.aborted_approaches;
  const std::string note = options_.checkpoint_note ? options_.checkpoint_note(cp) : "";
  if (Status st = onboard_->storage().snapshot(options_.checkpoint_path, note); !st)
    report_.checkpoint_error = st.error().message;
  checkpointed_flight_ = last_scored_;
  checkpoint_due_s_ = t.seconds() + options_.checkpoint_interval_s;
}

AutonomyRunReport SitlRun::run() {
  scheduler_.run_until(stop_.hard_end());
  // The station hears of the state the run ended in.
  if (onboard_->station() && !sim_->crash() && onboard_->running()) {
    onboard_->check_in_next_step();
    station_tick(scheduler_.now());
  }
  report_.sim_s = scheduler_.now().seconds();
  report_.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  if (onboard_->running()) finish();
  return std::move(report_);
}

// The run's last flight, checkpoint and figures.
void SitlRun::finish() {
  pass_events();
  const autonomy::Engine& engine = onboard_->engine();
  const bool crashed = sim_->crash().has_value();
  // The flight in the air when the run ended (a crash, or the end of time).
  if (!engine.flights().empty() && engine.flights().back().number > last_scored_) {
    end_flight(engine.last_flight(), crashed);
  } else if (continued_) {
    end_flight(*continued_, crashed);
  }
  // The end of a run on the ground is a checkpoint too: a longer --duration
  // resumes from exactly there.
  if (!options_.checkpoint_path.empty() && on_the_ground(engine.state()) && sim_->resting() &&
      !crashed)
    checkpoint(scheduler_.now());
  const RunTally tally = scorer_.tally();
  report_.landed_on_pad = tally.landed_on_pad;
  report_.landed_off_pad = tally.landed_off_pad;
  report_.emergency_landings = tally.emergency_landings;
  report_.crashes = tally.crashes;
  report_.searches = tally.searches;
  report_.landing_error_2sigma_major_m = tally.landing_error_2sigma_major_m;
  report_.landing_error_2sigma_minor_m = tally.landing_error_2sigma_minor_m;
  const auto mission_time = report_.time_in_state_s.find("mission");
  if (mission_time != report_.time_in_state_s.end() && report_.sim_s > 0.0)
    report_.data_flight_fraction = mission_time->second / report_.sim_s;
  if (crashed) {
    report_.crash_reason = sim_->crash()->reason;
    report_.crashes = 1;  // also when it came after a touchdown (a tip-over)
  }
  report_.final_state = std::string(autonomy::to_string(engine.state()));
  // The run's last moment closes battery.csv, unless a sample fell on it.
  if (options_.on_sample && scheduler_.now().seconds() > last_sample_s_) {
    options_.on_sample(RunSample{scheduler_.now().seconds(), sim_->battery().state_of_charge(),
                                 sim_->battery().terminal_voltage(),
                                 autonomy::to_string(engine.state())});
  }
  report_.engine_flight_count = engine.flight_count();
  if (engine.state() == MasterState::kGrounded)
    report_.grounded_reason = onboard_->grounded_reason();
  if (!report_.storage_error) report_.storage_error = engine.storage_error();
  if (const StationSession* station = onboard_->station()) {
    const StationLink& link = station->link();
    report_.downlinked = link.tally().downlinked;
    report_.downlinked_bytes = link.tally().downlinked_bytes;
    report_.downlink_s = link.tally().downlink_s;
    report_.link_interruptions = link.tally().interruptions;
    report_.link_error = link.last_error();
  }
  report_.final_soc = sim_->battery().state_of_charge();
  report_.on_pad = sim_->resting() && !crashed && scenario_.pad.contains(sim_->state().p_WB);
  report_.payload_error = onboard_->payload_error();
  if (payload::CaptureStore* captures = onboard_->captures()) {
    if (auto lost = captures->lost(); lost) report_.data_lost = *lost;
    report_.captures = captures->count();
    report_.capture_bytes = captures->total_bytes();
    report_.captures_refused = captures->refused();
  }
}

// A run that keeps no storage or captures leaves none behind.
void SitlRun::remove_temporary_files() {
  if (onboard_) onboard_->close_captures();
  if (options_.payload_dir.empty() && !payload_dir_.empty())
    std::filesystem::remove_all(payload_dir_);
  if (options_.storage_path.empty() && !storage_path_.empty()) {
    onboard_.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(storage_path_ + suffix);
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
  SitlRun run(vehicle, scenario, options);
  if (Status st = run.build(mission, std::move(planned).value(), *bundle); !st) return st.error();
  return run.run();
}

}  // namespace aerie::runtime
