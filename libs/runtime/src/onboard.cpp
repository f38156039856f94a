#include "aerie/runtime/onboard.hpp"

#include <algorithm>

#include "aerie/runtime/pad_relocalisation.hpp"
#include "aerie/vision/gray_image.hpp"

namespace aerie::runtime {

using autonomy::MasterState;
using Eigen::Vector3d;

uint64_t StackCommands::fly(std::shared_ptr<const guidance::Trajectory> t,
                            guidance::ElementType type, std::string label) {
  if (!t || t->empty()) return 0;
  return stack_.sequencer().append(std::move(t), type, std::move(label));
}

void StackCommands::engage_emergency_controller(Timestamp t) {
  stack_.sequencer().clear();
  stack_.control().engage_emergency_landing(t, ground_z_m_);
}

void StackCommands::set_navigation_sensors(bool on) {
  if (on != nav_on_) vehicle_.set_navigation_sensors(on);
  nav_on_ = on;
}

void StackCommands::set_camera(bool on) {
  if (on != camera_on_) vehicle_.set_camera(on);
  camera_on_ = on;
}

void StackCommands::set_payload(bool on) {
  if (on != payload_on_) vehicle_.set_payload(on);
  payload_on_ = on;
}

namespace {

// The camera rate the engine sees: frames processed over this window.
constexpr double kCameraRateWindow_s = 2.0;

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

// What the engine is told of an autopilot's estimator: valid or not (its own
// health checks are the autopilot's, and gate its arming).
msgs::EstimatorHealth autopilot_health(const msgs::StateEstimate& e) {
  msgs::EstimatorHealth h;
  h.initialised = e.valid;
  h.valid = e.valid;
  return h;
}

}  // namespace

Onboard::Onboard(const VehicleConfig& config, vehicle::Vehicle& vehicle, Scheduler& scheduler,
                 const estimation::EstimatorParams& estimator, const estimation::Site& site,
                 const vision::TagBundle& bundle, autonomy::EngineConfig engine,
                 const OnboardStorage& storage, CompanionFlight companion, GivenNavigation given)
    : config_(config),
      vehicle_(vehicle),
      geodetic_(site.lat_deg, site.lon_deg, site.alt_m),
      ekf_(vehicle, estimator, site),
      given_(std::move(given)),
      given_source_(ekf_, given_.state),
      companion_(companion),
      stack_(companion.on()
                 ? std::make_unique<FlightStack>(*companion.control, scheduler, *companion.state)
                 : std::make_unique<FlightStack>(config.control, vehicle, scheduler, navigation())),
      vision_(config.camera, bundle, config.vision),
      io_(*stack_, vehicle, companion.on() ? nullptr : &ekf_, vision_, site.home_p_WB->z()),
      engine_config_(std::move(engine)),
      where_(storage),
      recorder_(site) {}

Result<std::unique_ptr<Onboard>> Onboard::create(
    const VehicleConfig& config, vehicle::Vehicle& vehicle, Scheduler& scheduler,
    const estimation::EstimatorParams& estimator, const estimation::Site& site,
    const vision::TagBundle& bundle, autonomy::EngineConfig engine, const OnboardStorage& storage,
    CompanionFlight companion, GivenNavigation given) {
  // Companion mode: the autopilot arms and has the motors (no motor check).
  if (companion.on()) engine.params.takeoff.autopilot_arms = true;
  if (companion.on() && given.on())
    return Error{"a companion flies on its autopilot's estimate: no navigation may be given"};
  std::unique_ptr<Onboard> o(new Onboard(config, vehicle, scheduler, estimator, site, bundle,
                                         std::move(engine), storage, companion, std::move(given)));
  auto opened = autonomy::Storage::open(storage.storage_path, config.autonomy.storage_max_events);
  if (!opened) return opened.error();
  o->storage_ = std::move(opened).value();
  auto created = autonomy::Engine::create(o->engine_config_, o->storage_.get());
  if (!created) return created.error();
  o->engine_ = std::move(created).value();
  if (config.payload) {
    if (Status st = o->open_captures(); !st) return st.error();
  }
  return o;
}

StateSource& Onboard::navigation() {
  if (companion_.on()) return *companion_.state;
  if (given_.on()) return given_source_;
  return ekf_;
}

Status Onboard::open_captures() {
  captures_.reset();
  auto s = payload::CaptureStore::open(where_.payload_dir, where_.storage_path,
                                       where_.payload_quota_bytes);
  if (!s) return s.error();
  captures_ = std::move(s).value();
  return {};
}

void Onboard::start(Scheduler& scheduler) {
  const Duration period = Duration::period_of(kGuidanceRateHz);
  // Vehicle poses for the camera's latency compensation.
  scheduler.add("poses", Duration::period_of(50.0), [this](Timestamp t) {
    if (!io_.camera_on()) return;
    const msgs::StateEstimate e = stack_->state();
    poses_.add(t, geometry::Pose{e.q_WB, e.p_WB});
  });
  scheduler.add("vision", period, [this](Timestamp t) { vision_tick(t); });
  // Captures are tagged as they arrive (the camera's task runs just before).
  if (config_.payload) scheduler.add("payload", period, [this](Timestamp t) { payload_tick(t); });
}

void Onboard::vision_tick(Timestamp t) {
  for (const auto& frame : vehicle_.take_camera(t)) {
    const std::optional<geometry::Pose> T_WB = poses_.at(frame.t);
    const vision::FrameResult r = vision_.process(vision::view_of(frame.image), frame.t, T_WB);
    // §4.2: the pad in view re-localises the vehicle against its survey
    // (the onboard EKF's; an autopilot's estimator is its own).
    if (r.measurement && T_WB && !companion_.on())
      relocalise_on_pad(ekf_.estimator(), vision_.filter(), engine_config_.surveyed_pad.p_WP, *T_WB,
                        *r.measurement);
    // An autopilot's precision landing hears of it (LANDING_TARGET).
    if (r.measurement && companion_.pad_seen && vision_.filter().initialised())
      companion_.pad_seen(frame.t, vision_.filter().estimate().p_WP);
    frame_times_.push_back(frame.t);
    if (!r.detections.empty()) in_.last_tag_seen = frame.t;
    if (frame_observer_) frame_observer_(frame, r);
  }
  while (!frame_times_.empty() && (t - frame_times_.front()).seconds() > kCameraRateWindow_s)
    frame_times_.pop_front();
}

void Onboard::payload_tick(Timestamp t) {
  for (const msgs::ThermalImage& img : vehicle_.take_thermal(t)) {
    if (payload_error_ || !captures_) continue;
    if (Status st =
            recorder_.record(*captures_, img, navigation().estimate(t), engine_->flight_count());
        !st)
      payload_error_ = st.error().message;
  }
}

void Onboard::read_inputs(Timestamp t) {
  for (auto& b : vehicle_.take_battery(t)) battery_ = b;
  for (auto& c : vehicle_.take_charger(t)) charger_ = c;
  for (auto& r : vehicle_.take_rpm(t)) rpm_ = r;
  const ControlStatus c = stack_->control().status();
  in_.t = t;
  in_.state = navigation().estimate(t);
  in_.health = companion_.on() ? autopilot_health(in_.state) : ekf_.estimator().health();
  in_.reference = stack_->reference();
  const auto* cur = stack_->sequencer().current();
  in_.playing = cur ? std::optional<uint64_t>(cur->id) : std::nullopt;
  in_.armed = c.armed;
  in_.motors_idle = c.idle;
  in_.autopilot_in_control = c.taken_over;
  in_.emergency_controller = c.emergency;
  in_.thrust_mps2 = c.thrust_mps2;
  in_.hover_thrust_mps2 = c.hover_thrust_mps2;
  in_.camera_on = io_.camera_on();
  in_.camera_rate_hz = static_cast<double>(frame_times_.size()) / kCameraRateWindow_s;
  in_.pad = vision_.filter().estimate();
  if (given_.on()) {  // the true pad, once the filter has what it would land on
    in_.pad->p_WP = given_.p_WP;
    in_.pad->yaw = given_.yaw_WP;
  }
  in_.battery = battery_;
  in_.charger = charger_;
  in_.rpm = rpm_;
  in_.companion_checks = companion_.checks ? companion_.checks(t) : std::string();
}

void Onboard::step_engine() {
  engine_->step(in_, io_);
}

std::vector<autonomy::EventRecord> Onboard::take_events() {
  std::vector<autonomy::EventRecord> events = engine_->take_events();
  for (const autonomy::EventRecord& e : events) {
    if (e.to == "grounded" && e.from != "grounded")
      grounded_reason_ = e.detail.empty() ? e.event : e.detail;
  }
  return events;
}

Status Onboard::restart_computer() {
  engine_.reset();
  auto again = autonomy::Engine::create(engine_config_, storage_.get());
  if (!again) return again.error();
  engine_ = std::move(again).value();
  if (captures_) {
    if (Status st = open_captures(); !st) payload_error_ = st.error().message;
  }
  if (station_) {
    station_->reset();
    apply_station();
  }
  return {};
}

void Onboard::station_step(Timestamp t, bool up,
                           const std::function<void(const StationNote&)>& note) {
  if (!station_) return;
  station_->step(t, up, captures_.get(), [&](station::CheckIn& c) {
    fill_check_in(c, t, *engine_, in_.state.p_WB, battery_, geodetic_, grounded_reason_);
  });
  for (const StationNote& n : station_->take_notes()) note(n);
  apply_station();
}

// What the station said, applied: the campaign gates takeoffs (no takeoff
// before the start, none while paused; the end ends the mission), and a
// mission that passed the vehicle's checks is flown from the next takeoff,
// also by an engine restarted after a reset.
void Onboard::apply_station() {
  const auto& campaign = station_->campaign();
  engine_->set_paused(!campaign || *campaign == station::Campaign::kWaiting ||
                      *campaign == station::Campaign::kPaused);
  if (campaign && *campaign == station::Campaign::kEnded) engine_->command_mission_end();
  if (auto m = station_->take_mission()) {
    engine_config_.mission = m->mission;
    engine_config_.cyclic = m->cyclic;
    engine_config_.geofence = m->geofence;
    engine_config_.mission_name = m->name;
    engine_config_.mission_version = m->version;
    engine_->set_mission(std::move(*m));
  }
}

}  // namespace aerie::runtime
