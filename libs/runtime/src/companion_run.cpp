#include "aerie/runtime/companion_run.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <variant>

#include "aerie/companion/autopilot_view.hpp"
#include "aerie/companion/stream_requests.hpp"
#include "aerie/mavlink/local_ned.hpp"
#include "aerie/runtime/companion_vehicle.hpp"
#include "aerie/runtime/offboard_control.hpp"
#include "aerie/runtime/onboard.hpp"
#include "aerie/runtime/run_stop.hpp"
#include "aerie/runtime/sitl_site.hpp"

namespace aerie::runtime {

namespace ml = mavlink;
using Clock = std::chrono::steady_clock;

namespace {

// How long one pass of the loop waits for the autopilot's next message [ms]:
// its state arrives at 50 Hz, the guidance runs at 20 Hz.
constexpr int kPollMs = 5;

constexpr uint8_t kMavTypeOnboardController = 18;  // MAV_TYPE_ONBOARD_CONTROLLER
constexpr uint8_t kMavStateActive = 4;             // MAV_STATE_ACTIVE

std::string address_text(const ml::LinkAddress& a) {
  if (a.kind == ml::LinkAddress::Kind::kSerial) return a.device;
  return a.host + ":" + std::to_string(a.port);
}

const char* firmware_name(ml::Autopilot a) {
  return a == ml::Autopilot::kPx4 ? "PX4" : "ArduPilot";
}

// What the companion reads, at the rates the vehicle file asks for.
std::vector<companion::StreamRate> asked_rates(const companion::CompanionParams& p) {
  if (!p.ask_rates) return {};
  return {{ml::LocalPositionNed::kId, p.state_rate_hz},
          {ml::AttitudeQuaternion::kId, p.state_rate_hz},
          {ml::HighresImu::kId, p.state_rate_hz},
          {ml::ExtendedSysState::kId, p.status_rate_hz},
          {ml::BatteryStatus::kId, p.status_rate_hz}};
}

class CompanionRun {
 public:
  CompanionRun(const VehicleConfig& vehicle, const sim::Scenario& site,
               const guidance::MissionSpec& mission, guidance::Trajectory planned,
               const vision::TagBundle& bundle, const CompanionRunOptions& options,
               std::unique_ptr<ml::Transport> transport, std::unique_ptr<CameraSource> camera)
      : options_(options),
        config_(vehicle),
        scenario_(site),
        mission_(mission),
        planned_(std::move(planned)),
        bundle_(bundle),
        params_(*vehicle.companion),
        self_{params_.autopilot_system_id, params_.own_component_id},
        autopilot_{params_.autopilot_system_id, params_.autopilot_component_id},
        transport_(std::move(transport)),
        camera_(std::move(camera)),
        vehicle_(reader_.view(), *camera_),
        state_(reader_.view(), params_.estimate_timeout_s),
        control_(params_.offboard, params_.autopilot, self_, autopilot_, reader_.view()),
        rates_(asked_rates(params_), params_.offboard.commands, self_, autopilot_),
        stop_({options.duration_s, options.finish_flight_s}) {
    // The payload camera is not on the companion's side in this program.
    config_.payload.reset();
  }
  ~CompanionRun() { remove_storage(); }
  CompanionRun(const CompanionRun&) = delete;
  CompanionRun& operator=(const CompanionRun&) = delete;

  [[nodiscard]] Result<CompanionRunReport> run();

 private:
  [[nodiscard]] double wall_s() const {
    return std::chrono::duration<double>(Clock::now() - wall_start_).count();
  }
  void receive();
  [[nodiscard]] Status check_link();
  [[nodiscard]] Status build(Timestamp t0);
  [[nodiscard]] CompanionFlight companion_flight();
  void tick(Timestamp t);
  void report_flights();
  void send(const ml::Message& m);
  void send_heartbeat_if_due();
  void remove_storage();

  const CompanionRunOptions& options_;
  VehicleConfig config_;
  const sim::Scenario& scenario_;
  const guidance::MissionSpec& mission_;
  guidance::Trajectory planned_;
  const vision::TagBundle& bundle_;
  companion::CompanionParams params_;
  ml::Endpoint self_, autopilot_;
  std::unique_ptr<ml::Transport> transport_;
  ml::Parser parser_;
  companion::TelemetryReader reader_;
  std::unique_ptr<CameraSource> camera_;
  CompanionVehicle vehicle_;
  AutopilotStateSource state_;
  OffboardControl control_;
  companion::StreamRequests rates_;
  std::unique_ptr<Scheduler> scheduler_;
  std::unique_ptr<Onboard> onboard_;
  std::vector<ml::Message> outbox_;  // from the onboard tasks (LANDING_TARGET)
  RunStopRule stop_;
  Timestamp t0_;
  std::string storage_path_;
  const Clock::time_point wall_start_ = Clock::now();
  double next_heartbeat_s_ = 0.0;  // on the wall clock, then on the autopilot's
  bool heartbeat_on_clock_ = false;
  int reported_ = 0;          // the last flight reported to the station
  double next_hour_s_ = 0.0;  // flown time of the next resources row
  uint8_t sequence_ = 0;
  bool done_ = false, rates_said_ = false;
  CompanionRunReport report_;
};

void CompanionRun::send(const ml::Message& m) {
  if (auto bytes = ml::encode(m, self_, sequence_++)) (void)transport_->send(*bytes);
}

// The companion's heartbeat (an onboard controller, no autopilot of its
// own), at heartbeat_hz on the autopilot's clock once it is known (the
// companion's clock: a simulation paced faster than the wall clock hears it
// at its own pace, as ArduPilot's GCS failsafe must), on the wall clock
// before.
void CompanionRun::send_heartbeat_if_due() {
  const std::optional<Timestamp>& clock = reader_.view().clock;
  const double now = clock ? clock->seconds() : wall_s();
  if (clock && !heartbeat_on_clock_) {  // the clock has just become known
    heartbeat_on_clock_ = true;
    next_heartbeat_s_ = now;
  }
  if (now < next_heartbeat_s_) return;
  ml::Heartbeat h;
  h.type = kMavTypeOnboardController;
  h.autopilot = ml::kAutopilotInvalid;
  h.system_status = kMavStateActive;
  send(h);
  next_heartbeat_s_ = now + 1.0 / params_.heartbeat_hz;
}

void CompanionRun::receive() {
  std::vector<ml::Frame> frames;
  (void)transport_->poll(parser_, frames, kPollMs);  // a failed read is counted there
  const double wall = wall_s();
  for (const ml::Frame& f : frames) {
    const auto m = ml::decode(f);
    if (!m) continue;
    reader_.on_message(*m, f.from, wall);
    const auto* ack = std::get_if<ml::CommandAck>(&*m);
    if (ack && reader_.view().clock) {
      control_.session().on_ack(*reader_.view().clock, *ack, f.from);
      rates_.on_ack(*reader_.view().clock, *ack, f.from);
    }
  }
  const double t_s = reader_.view().clock ? reader_.view().clock->seconds() : 0.0;
  for (std::string& text : reader_.take_texts()) {
    if (options_.on_autopilot_text) options_.on_autopilot_text(t_s, text);
    report_.autopilot_texts.push_back(std::move(text));
  }
}

// The autopilot heard, the one the vehicle file names, and not silent.
Status CompanionRun::check_link() {
  const companion::AutopilotView& v = reader_.view();
  const std::string where = address_text(options_.autopilot);
  if (!v.autopilot) {
    if (wall_s() > params_.connect_timeout_s)
      return Error{"no autopilot heard at " + where + " in " +
                   std::to_string(static_cast<int>(params_.connect_timeout_s)) +
                   " s (companion.connect_timeout_s): is it running, at that address?"};
    return {};
  }
  if (*v.autopilot != autopilot_)
    return Error{
        "the autopilot at " + where + " is system " + std::to_string(v.autopilot->system_id) +
        " component " + std::to_string(v.autopilot->component_id) +
        ", but the vehicle file's companion.system_id and component_id say " +
        std::to_string(autopilot_.system_id) + " and " + std::to_string(autopilot_.component_id)};
  if (v.firmware != params_.autopilot)
    return Error{"the autopilot at " + where + " says in its heartbeat that it runs " +
                 (v.firmware ? firmware_name(*v.firmware) : "neither PX4 nor ArduPilot") +
                 ", but the vehicle file's companion.autopilot is " +
                 ml::to_string(params_.autopilot)};
  if (reader_.link_lost(wall_s(), params_.link_timeout_s))
    return Error{"the autopilot at " + where + " has been silent for more than " +
                 std::to_string(static_cast<int>(params_.link_timeout_s)) +
                 " s (companion.link_timeout_s)"};
  return {};
}

// The onboard software, once the autopilot's clock is known: it starts there.
Status CompanionRun::build(Timestamp t0) {
  t0_ = t0;
  scheduler_ = std::make_unique<Scheduler>(t0);
  storage_path_ = options_.storage_path;
  if (storage_path_.empty()) {
    storage_path_ = (std::filesystem::temp_directory_path() /
                     ("aerie_vehicle_" + std::to_string(::getpid()) + ".sqlite"))
                        .string();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(storage_path_ + suffix);
  }
  const estimation::Site site = site_of(scenario_, config_.sim.model);
  auto onboard = Onboard::create(
      config_, vehicle_, *scheduler_, config_.estimator, site, bundle_,
      engine_config_for(config_, scenario_, mission_, planned_, site, options_.max_flights),
      {storage_path_, "", 0}, companion_flight());
  if (!onboard) return onboard.error();
  onboard_ = std::move(onboard).value();
  onboard_->start(*scheduler_);
  onboard_->stack().set_pilot([this](Timestamp t) { tick(t); });
  if (!options_.station_url.empty()) {
    auto client = station::StationClient::create(options_.station_url, options_.station_token, 2.0);
    if (!client) return client.error();
    onboard_->attach_station(std::make_unique<StationSession>(
        std::make_unique<StationLink>(std::move(client).value(), scenario_.link_mbps,
                                      1.0 / kGuidanceRateHz),
        config_, kStationCheckInPeriod_s, 0, mission_context(scenario_, config_)));
  }
  return {};
}

// What the onboard software flies on in companion mode: the autopilot's
// estimate and flight control; the pad, told to the autopilot as a landing
// target; and the companion's own pre-arm check, its camera.
CompanionFlight CompanionRun::companion_flight() {
  CompanionFlight c;
  c.state = &state_;
  c.control = &control_;
  c.pad_seen = [this](Timestamp t, const Eigen::Vector3d& p_WP) {
    outbox_.emplace_back(ml::landing_target_of(p_WP, t));
  };
  c.checks = [this](Timestamp t) { return vehicle_.camera_problem(t, params_.camera_timeout_s); };
  return c;
}

// Each flight, once it has touched down, passed on and reported to the
// station (the engine's view: where it thinks it landed, in the pad frame).
void CompanionRun::report_flights() {
  StationSession* station = onboard_->station();
  const auto& flights = onboard_->engine().flights();
  if (flights.empty() || flights.back().number <= reported_ || flights.back().touchdown_s < 0.0)
    return;
  const autonomy::FlightRecord& f = flights.back();
  reported_ = f.number;
  if (options_.on_flight) options_.on_flight(f);
  if (station)
    station->report_flight(f, f.outcome, onboard_->inputs().state.p_WB,
                           onboard_->engine_config().surveyed_pad);
}

// The engine's tick (the flight stack's guidance group), then the stopping rule.
void CompanionRun::tick(Timestamp t) {
  onboard_->read_inputs(t);
  onboard_->step_engine();
  for (autonomy::EventRecord& e : onboard_->take_events()) {
    if (options_.on_event) options_.on_event(e);
    report_.events.push_back(std::move(e));
  }
  const companion::AutopilotView& v = reader_.view();
  const bool resting = v.landed.value_or(true) && !v.armed;
  const autonomy::MasterState s = onboard_->engine().state();
  report_flights();
  const double flown_s = (t - t0_).seconds();
  if (options_.hourly && flown_s >= next_hour_s_) {
    next_hour_s_ += 3600.0;
    options_.hourly(flown_s, wall_s(), onboard_->engine().flight_count());
  }
  // The station's link: up while the vehicle rests on the pad.
  const bool on_pad =
      resting && (s == autonomy::MasterState::kCharging || s == autonomy::MasterState::kStandby ||
                  s == autonomy::MasterState::kIdle);
  onboard_->station_step(t, on_pad, [this](const StationNote& n) {
    const std::string st(autonomy::to_string(onboard_->engine().state()));
    autonomy::EventRecord e{n.t_s, n.event, st, st, n.detail};
    if (options_.on_event) options_.on_event(e);
    report_.events.push_back(std::move(e));
  });
  if (stop_.update(Timestamp::from_ns((t - t0_).ns()), s, resting, false) != RunStop::kGoOn) {
    done_ = true;
    scheduler_->request_stop();
  }
}

Result<CompanionRunReport> CompanionRun::run() {
  while (!done_) {
    receive();
    if (Status st = check_link(); !st) return st.error();
    send_heartbeat_if_due();
    if (options_.stop_requested && options_.stop_requested()) {
      report_.interrupted = true;
      break;
    }
    const std::optional<Timestamp> clock = reader_.view().clock;
    if (!clock || !reader_.view().autopilot) continue;
    if (!onboard_) {
      if (Status st = build(*clock); !st) return st.error();
    }
    scheduler_->run_until(*clock);
    for (ml::Message& m : control_.take_messages(*clock)) outbox_.push_back(std::move(m));
    for (const ml::CommandLong& c : rates_.step(*clock)) outbox_.emplace_back(c);
    if (rates_.done() && !rates_said_) {
      rates_said_ = true;
      report_.rates_refused = rates_.refusals();
      if (!report_.rates_refused.empty() && options_.on_note)
        options_.on_note(clock->seconds(), "telemetry rates not taken: " + report_.rates_refused);
    }
    for (const ml::Message& m : outbox_) {
      if (std::holds_alternative<ml::SetPositionTargetLocalNed>(m)) ++report_.setpoints_sent;
      if (std::holds_alternative<ml::CommandLong>(m)) ++report_.commands_sent;
      if (std::holds_alternative<ml::LandingTarget>(m)) ++report_.landing_targets_sent;
      send(m);
    }
    outbox_.clear();
  }
  report_.wall_s = wall_s();
  if (onboard_) {
    report_.flown_s = (scheduler_->now() - t0_).seconds();
    const autonomy::Engine& engine = onboard_->engine();
    report_.flights = engine.flights();
    report_.final_state = std::string(autonomy::to_string(engine.state()));
    if (engine.state() == autonomy::MasterState::kGrounded)
      report_.grounded_reason = onboard_->grounded_reason();
  }
  report_.heartbeats_heard = reader_.view().heartbeats;
  report_.camera_frames = camera_->frames();
  report_.camera_error = camera_->last_error();
  return std::move(report_);
}

// A run that keeps no storage leaves none behind.
void CompanionRun::remove_storage() {
  if (!options_.storage_path.empty() || storage_path_.empty()) return;
  onboard_.reset();
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(storage_path_ + suffix);
}

}  // namespace

Result<CompanionSetup> prepare_companion(const VehicleConfig& vehicle, const sim::Scenario& site,
                                         const guidance::MissionSpec& mission) {
  if (!vehicle.companion)
    return Error{"vehicle " + vehicle.name +
                 ": its file has no companion: section, which aerie vehicle needs (the "
                 "autopilot it flies beside, docs/companion.md)"};
  auto planned = guidance::build_mission_trajectory(mission, vehicle.limits, vehicle.planner);
  if (!planned)
    return mission.source.empty()
               ? Error{"mission " + mission.name + ": " + planned.error().message}
               : planned.error();
  auto bundle = vision::load_bundle_file(site.bundle_path);
  if (!bundle) return bundle.error();
  return CompanionSetup{&vehicle, &site, &mission, std::move(planned).value(),
                        std::move(bundle).value()};
}

Result<CompanionRunReport> run_companion(CompanionSetup setup, std::unique_ptr<CameraSource> camera,
                                         const CompanionRunOptions& options) {
  if (!camera) return Error{"aerie vehicle needs its navigation camera"};
  auto transport = ml::open_transport(options.autopilot);
  if (!transport) return transport.error();
  CompanionRun run(*setup.vehicle, *setup.site, *setup.mission, std::move(setup.planned),
                   setup.bundle, options, std::move(transport).value(), std::move(camera));
  return run.run();
}

}  // namespace aerie::runtime
