#include "aerie/autonomy/engine.hpp"

#include <algorithm>
#include <cstdio>

#include "aerie/geometry/rotation.hpp"

namespace aerie::autonomy {

using S = MasterState;
using E = Event;

Engine::Engine(EngineConfig config, Storage* storage)
    : c_(std::move(config)),
      storage_(storage),
      takeoff_(c_.params.takeoff, c_.planner),
      mission_(c_.planner),
      landing_(c_.params.landing, c_.planner),
      emergency_(c_.params.emergency, c_.planner),
      battery_(c_.params.battery),
      policy_(c_.params.battery, c_.params.landing.return_speed_mps,
              c_.params.landing.approach_altitude_m),
      health_(HealthParams{.state_lost_s = c_.params.state_lost_s,
                           .min_camera_rate_hz = c_.params.min_camera_rate_hz,
                           .camera_grace_s = c_.params.camera_grace_s,
                           .min_armed_rpm = c_.params.min_armed_rpm,
                           .motor_rpm_low_s = c_.params.motor_rpm_low_s,
                           .hold = c_.params.hold}),
      home_(c_.surveyed_home_p_WB),
      pad_(c_.surveyed_pad) {}

Result<std::unique_ptr<Engine>> Engine::create(EngineConfig config, Storage* storage) {
  if (!config.mission || config.mission->empty()) return Error{"the engine needs a mission"};
  std::unique_ptr<Engine> e(new Engine(std::move(config), storage));
  if (Status s = e->resume(); !s) return s.error();
  return e;
}

Status Engine::resume() {
  if (!storage_) return {};
  auto home = storage_->home();
  if (!home) return home.error();
  if (*home) {
    home_ = **home;
  } else if (Status s = storage_->save_home(home_); !s) {
    return s;
  }
  auto pad = storage_->pad();
  if (!pad) return pad.error();
  if (*pad) {
    pad_ = **pad;
  } else if (Status s = storage_->save_pad(pad_); !s) {
    return s;
  }
  auto n = storage_->flight_count();
  if (!n) return n.error();
  flight_count_ = *n;
  auto aborts = storage_->takeoff_aborts();
  if (!aborts) return aborts.error();
  takeoff_aborts_ = *aborts;
  auto soc = storage_->state_of_charge();
  if (!soc) return soc.error();
  if (*soc) battery_.restore(**soc);
  auto st = storage_->master_state();
  if (!st) return st.error();
  // A state on the pad resumes as it was: after a restart the vehicle is
  // where a motors-off state left it. A state in the air: if the vehicle
  // still flies at the first step, the safe continuation is to go home and
  // land (the mission is abandoned).
  const std::optional<MasterState> s = *st ? master_state_named(**st) : std::nullopt;
  if (s && MasterStateMachine::airborne(*s)) {
    resumed_airborne_ = true;
  } else if (s) {
    master_ = MasterStateMachine(*s);
  }
  return {};
}

std::vector<EventRecord> Engine::take_events() {
  std::vector<EventRecord> out;
  out.swap(events_);
  return out;
}

void Engine::check(Status s) {
  if (s) {
    storage_failing_.reset();
    return;
  }
  if (!storage_error_) storage_error_ = s.error().message;
  if (!storage_failing_) storage_failure_unlogged_ = true;  // a new streak of failures
  storage_failing_ = s.error().message;
}

void Engine::begin_flight(int number, double takeoff_s) {
  flights_.push_back({});
  flights_.back().number = number;
  flights_.back().takeoff_s = takeoff_s;
  battery_.reset_min_soc();
  position_lost_ = false;
  fence_breached_ = false;
  fence_inside_since_.reset();
}

void Engine::end_flight(const VehicleInputs& in, const char* outcome) {
  if (flights_.empty() || flights_.back().touchdown_s >= 0.0) return;
  FlightRecord& f = flights_.back();
  f.touchdown_s = in.t.seconds();
  f.outcome = outcome;
  f.min_soc = battery_.min_soc();
}

FlightRecord Engine::last_flight() const {
  FlightRecord f = flights_.back();
  if (f.touchdown_s < 0.0) f.min_soc = battery_.min_soc();
  return f;
}

void Engine::log(const VehicleInputs& in, const std::string& event, MasterState from,
                 MasterState to, std::string detail) {
  events_.push_back({in.t.seconds(), event, std::string(to_string(from)),
                     std::string(to_string(to)), std::move(detail)});
  if (storage_) {
    const EventRecord& r = events_.back();
    check(storage_->log_event(r.t_s, r.event, r.from, r.to, r.detail));
  }
}

bool Engine::drifting_from_home(const VehicleInputs& in) const {
  const Eigen::Vector2d drift = in.state.p_WB.head<2>() - in.reference.p_WB.head<2>();
  const Eigen::Vector2d to_home = home_.head<2>() - in.state.p_WB.head<2>();
  return drift.dot(to_home) < 0.0;
}

void Engine::raise(Event e, const VehicleInputs& in, VehicleCommands& cmd, std::string detail) {
  const S from = state();
  const bool hold_lost = e == E::kPositionNotHeld || e == E::kPositionNotHeldHomeUpwind;
  if (hold_lost) {
    position_lost_ = true;
    if (detail.empty()) {
      char why[128];
      std::snprintf(why, sizeof why,
                    "tracking error above %.1f m for %.1f s, not closing (up to %.1f m): a "
                    "wind beyond the vehicle's limit?",
                    c_.params.hold.max_error_m, c_.params.hold.time_s, health_.worst_tracking_m());
      detail = why;
    }
  }
  const S to = master_.react(e);
  if (to == S::kGrounded && from != S::kGrounded) {
    grounded_reason_ = detail.empty() ? std::string(to_string(e)) : detail;
  }
  log(in, std::string(to_string(e)), from, to, std::move(detail));
  if (to == from) return;
  leave(from, cmd);
  // After position_not_held the next state gets its own chance (and event);
  // across the other transitions the references join up (the takeoff ends
  // where the mission starts), so a drift that began in one phase is not
  // forgiven by the next.
  if (hold_lost) health_.rearm_position_hold();
  enter(to, in, cmd);
  if (storage_) check(storage_->save_state(std::string(to_string(to)), mission_.mission_s()));
}

LandingGoal Engine::landing_goal(double approach_altitude_m) const {
  LandingGoal g;
  g.home_p_WB = home_;
  g.pad_p_WP = pad_.p_WP;
  g.pad_yaw = pad_.yaw;
  g.rest_height_m = c_.rest_height_m;
  g.q_BC = c_.q_BC;
  g.approach_altitude_m = approach_altitude_m;
  return g;
}

void Engine::leave(MasterState s, VehicleCommands& cmd) {
  switch (s) {
    case S::kTakeoff:
      takeoff_.abort(cmd);
      break;
    case S::kMission:
      mission_.abort(cmd);
      break;
    case S::kLanding:
      landing_.abort(cmd);
      if (!flights_.empty()) {
        // The landing's record, however it ended (touchdown or not).
        FlightRecord& f = flights_.back();
        f.search_s = landing_.search_s();
        f.searched = landing_.searched();
        f.approaches = landing_.approaches();
      }
      break;
    case S::kRelanding:
      takeoff_.abort(cmd);
      landing_.abort(cmd);
      break;
    case S::kEmergencyLanding:
      emergency_.abort(cmd);
      break;
    default:
      break;
  }
}

void Engine::enter(MasterState s, const VehicleInputs& in, VehicleCommands& cmd) {
  switch (s) {
    case S::kTakeoff:
      adopt_pending_mission(in);
      takeoff_.start({home_, 0.0, false, 0.0}, in.t);
      break;
    case S::kStandby:
      retry_at_s_ = in.t.seconds() + backoff_s(takeoff_aborts_);
      cmd.disarm();
      cmd.set_navigation_sensors(false);
      break;
    case S::kMission:
      mission_.start(
          {std::make_shared<const guidance::Trajectory>(c_.mission->translated(home_)), c_.cyclic});
      break;
    case S::kLanding:
      landing_.start(landing_goal(0.0), in.t);
      break;
    case S::kEmergencyLanding:
      emergency_.start(in.t, position_lost_);
      break;
    case S::kEmergencyControl:
      cmd.set_camera(false);
      cmd.engage_emergency_controller(in.t);
      break;
    case S::kCharging:
      touchdown_t_ = in.t.seconds();
      contact_ = false;
      end_flight(in, "pad");
      cmd.set_camera(false);
      break;
    case S::kRelanding:
      takeoff_.start({home_, 0.0, true, c_.params.charging.hop_height_m}, in.t);
      break;
    case S::kAutopilotControl:
      took_over_ = true;
      cmd.set_camera(false);
      break;
    case S::kLandedAway:
      end_flight(in, took_over_ ? "autopilot" : "emergency");
      took_over_ = false;
      cmd.disarm();
      cmd.set_camera(false);
      break;
    case S::kGrounded:
      if (!flights_.empty() && flights_.back().touchdown_s < 0.0 &&
          flights_.back().outcome.empty()) {
        flights_.back().outcome = "grounded";
      }
      cmd.disarm();
      cmd.set_navigation_sensors(false);
      break;
    case S::kDone:
      cmd.set_navigation_sensors(false);
      break;
    case S::kIdle:
      break;
  }
}

void Engine::adopt_pending_mission(const VehicleInputs& in) {
  if (!pending_mission_) return;
  MissionUpdate m = std::move(*pending_mission_);
  pending_mission_.reset();
  c_.mission = std::move(m.mission);
  c_.cyclic = m.cyclic;
  c_.geofence = std::move(m.geofence);
  c_.mission_name = std::move(m.name);
  c_.mission_version = m.version;
  log(in, "mission_adopted", state(), state(),
      c_.mission_name + " version " + std::to_string(c_.mission_version));
}

void Engine::check_geofence(const VehicleInputs& in, VehicleCommands& cmd) {
  const S s = state();
  const bool fenced =
      s == S::kTakeoff || s == S::kMission || s == S::kLanding || s == S::kRelanding;
  if (!c_.geofence || c_.geofence->empty() || !fenced || !in.health.valid || in.motors_idle ||
      !in.armed) {
    return;
  }
  const Eigen::Vector2d p = (in.state.p_WB - home_).head<2>();
  if (c_.geofence->contains(p)) {
    if (!fence_inside_since_) fence_inside_since_ = in.t;
    if ((in.t - *fence_inside_since_).seconds() >= c_.params.geofence_rearm_s) {
      fence_breached_ = false;
    }
    return;
  }
  fence_inside_since_.reset();
  if (fence_breached_) return;
  fence_breached_ = true;
  char why[128];
  std::snprintf(why, sizeof why, "the estimate, (%.1f, %.1f) m from home, is outside the geofence",
                p.x(), p.y());
  raise(E::kGeofenceBreach, in, cmd, why);
}

void Engine::log_pause(const VehicleInputs& in) {
  if (paused_ == paused_logged_) return;
  paused_logged_ = paused_;
  log(in, paused_ ? "campaign_paused" : "campaign_resumed", state(), state());
}

void Engine::collect(Autopilot& a, const VehicleInputs& in, VehicleCommands& cmd) {
  for (Event e : a.take_events()) raise(e, in, cmd);
}

bool Engine::run(Autopilot& a, const char* what, Event succeeded, Event failed,
                 const VehicleInputs& in, VehicleCommands& cmd) {
  const MasterState before = state();
  a.step(in, cmd);
  collect(a, in, cmd);
  if (state() != before) return true;  // an event of the autopilot moved the master
  if (a.status() == ActionStatus::kSucceeded) {
    raise(succeeded, in, cmd);
    return true;
  }
  if (a.status() == ActionStatus::kFailed) {
    raise(failed, in, cmd, std::string(what) + ": " + a.result());
    return true;
  }
  return false;
}

double Engine::backoff_s(int aborts) const {
  const auto& p = c_.params.takeoff;
  double b = p.retry_backoff_s;
  for (int i = 1; i < aborts && b < p.retry_backoff_max_s; ++i) b *= 2.0;
  return std::min(b, p.retry_backoff_max_s);
}

void Engine::go(Event takeoff, const VehicleInputs& in, VehicleCommands& cmd) {
  // Checked before every takeoff: a charge short of the takeoff level is
  // charged first (at boot, the pack may be half empty).
  if (!battery_.known()) {
    raise(E::kChargeNeeded, in, cmd, "no battery report: charge first");
  } else if (battery_.soc() < c_.params.battery.takeoff_soc) {
    char why[96];
    std::snprintf(why, sizeof why, "charge %.0f %% below the takeoff level %.0f %%",
                  100.0 * battery_.soc(), 100.0 * c_.params.battery.takeoff_soc);
    raise(E::kChargeNeeded, in, cmd, why);
  } else {
    raise(takeoff, in, cmd);
  }
}

void Engine::takeoff_stopped(const std::string& reason, const VehicleInputs& in,
                             VehicleCommands& cmd) {
  ++takeoff_aborts_;
  if (storage_) check(storage_->save_takeoff_aborts(takeoff_aborts_));
  const std::string n = std::to_string(takeoff_aborts_);
  if (takeoff_aborts_ >= c_.params.takeoff.max_aborted_takeoffs) {
    raise(E::kTakeoffFailed, in, cmd, "persistent: " + n + " takeoffs in a row aborted; " + reason);
  } else {
    char retry[64];
    std::snprintf(retry, sizeof retry, " (abort %s, retry in %.0f s)", n.c_str(),
                  backoff_s(takeoff_aborts_));
    raise(E::kTakeoffAborted, in, cmd, reason + retry);
  }
}

void Engine::lifted_off(const VehicleInputs& in) {
  ++flight_count_;
  if (storage_) check(storage_->save_flight_count(flight_count_));
  begin_flight(flight_count_, in.t.seconds());
  flights_.back().takeoff_health = preflight_problems(in.health);
  flights_.back().mission_name = c_.mission_name;
  flights_.back().mission_version = c_.mission_version;
  if (takeoff_aborts_ > 0) {
    takeoff_aborts_ = 0;
    if (storage_) check(storage_->save_takeoff_aborts(0));
  }
}

void Engine::standby_step(const VehicleInputs& in, VehicleCommands& cmd) {
  if (end_requested_) {
    raise(E::kMissionEndCommand, in, cmd);
  } else if (!paused_ && in.t.seconds() >= retry_at_s_) {
    go(E::kRetryTakeoff, in, cmd);
  }
}

void Engine::charging_step(const VehicleInputs& in, VehicleCommands& cmd) {
  const auto& p = c_.params.charging;
  if (storage_ && battery_.known() && in.t.seconds() - soc_saved_s_ >= 60.0) {
    check(storage_->save_state_of_charge(battery_.soc()));
    soc_saved_s_ = in.t.seconds();
  }
  const bool current = in.charger && in.charger->current_a >= p.min_current_a;
  const bool full = in.charger && in.charger->state == msgs::ChargerState::kFull;
  if ((current || full) && !contact_) {
    contact_ = true;
    contact_soc_ = battery_.soc();
    contact_t_s_ = in.t.seconds();
    charge_retries_ = 0;
    cmd.set_navigation_sensors(false);  // the estimator restarts at takeoff
  }
  if (!contact_ && in.t.seconds() - touchdown_t_ > p.contact_timeout_s) {
    if (charge_retries_ < p.max_retries) {
      ++charge_retries_;
      raise(E::kChargingFailed, in, cmd);
    } else {
      raise(E::kChargeRetriesExhausted, in, cmd);
    }
    return;
  }
  // The operator's end: done once the charger says the pack is full (paper
  // §3: the vehicle stays charged on the pad, the charger on).
  if (end_requested_) {
    if (contact_ && full) raise(E::kMissionEndCommand, in, cmd);
    return;
  }
  // Charged enough: the next flight, unless paused (the vehicle waits on
  // the pad) or the run's last flight has been flown.
  if (contact_ && (full || battery_.soc() >= c_.params.battery.takeoff_soc)) {
    if (c_.max_flights > 0 && flight_count_ >= c_.max_flights) {
      end_requested_ = true;
      raise(E::kMissionEndCommand, in, cmd);
    } else if (!paused_) {
      raise(E::kChargingComplete, in, cmd);
    }
  }
}

double Engine::next_flight_s(Timestamp t) const {
  if (paused_ || end_requested_) return -1.0;
  const double now = t.seconds();
  switch (state()) {
    case S::kIdle:
      return 0.0;
    case S::kStandby:
      return std::max(0.0, retry_at_s_ - now);
    case S::kCharging: {
      const double target = c_.params.battery.takeoff_soc;
      if (!contact_ || !battery_.known()) return -1.0;
      if (battery_.soc() >= target) return 0.0;
      // The charge rate over at least a minute of charging.
      const double dt = now - contact_t_s_, gained = battery_.soc() - contact_soc_;
      if (dt < 60.0 || gained <= 0.0) return -1.0;
      return (target - battery_.soc()) * dt / gained;
    }
    default:
      return -1.0;
  }
}

void Engine::step(const VehicleInputs& in, VehicleCommands& cmd) {
  step_state(in, cmd);
  cmd.set_payload(state() == S::kMission && mission_.collecting());
}

void Engine::step_state(const VehicleInputs& in, VehicleCommands& cmd) {
  const bool flying = MasterStateMachine::airborne(state());
  battery_.update(in.t, in.battery, in.charger, flying && in.armed);
  if (!started_) {
    started_ = true;
    if (state() == S::kIdle && resumed_airborne_ && in.armed && !in.motors_idle) {
      // The flight in progress continues under the new engine.
      begin_flight(flight_count_, -1.0);
      raise(E::kResumedInFlight, in, cmd);
    } else if (state() == S::kIdle) {
      // The first takeoff is decided below, once the battery has reported.
    } else {
      log(in, "resume", state(), state());
      if (state() == S::kCharging || state() == S::kStandby) enter(state(), in, cmd);
    }
    return;
  }
  if (storage_failure_unlogged_ && storage_failing_) {
    storage_failure_unlogged_ = false;
    log(in, std::string(to_string(E::kStorageFailed)), state(), state(), *storage_failing_);
  }
  // Companion mode: the autopilot flying on its own (its failsafe, an
  // operator) is obeyed, never fought; nothing more is commanded.
  if (flying && state() != S::kAutopilotControl && !in.autopilot_in_control.empty()) {
    raise(E::kAutopilotTookOver, in, cmd, in.autopilot_in_control);
    return;
  }
  // In the air: the state means it and the loops fly (not idling on the pad).
  for (Event e : health_.update(in, flying && in.armed && !in.motors_idle)) {
    raise(e == E::kPositionNotHeld && drifting_from_home(in) ? E::kPositionNotHeldHomeUpwind : e,
          in, cmd);
  }
  for (const std::string& w : health_.warnings_changed()) log(in, "health:" + w, state(), state());
  check_geofence(in, cmd);
  log_pause(in);

  auto battery_check = [&](bool may_end_mission) {
    const Eigen::Vector3d d = in.state.p_WB - home_;
    const BatteryAssessment a = policy_.assess(in.t, battery_, d.head<2>().norm(), d.z());
    if (a.critical) {
      raise(E::kBatteryCritical, in, cmd);
    } else if (a.low && may_end_mission) {
      raise(E::kBatteryLow, in, cmd);
    }
  };

  switch (state()) {
    case S::kTakeoff: {
      // Pre-flight: the storage must take writes (it holds what a restart
      // resumes from); the state saved on entering the takeoff was the probe.
      if (storage_failing_ && !takeoff_.lifted()) {
        takeoff_.abort(cmd);
        cmd.disarm();
        takeoff_stopped("storage: " + *storage_failing_, in, cmd);
        return;
      }
      const MasterState before = state();
      takeoff_.step(in, cmd);
      for (Event e : takeoff_.take_events()) {
        if (e == E::kLiftoff) lifted_off(in);
        raise(e, in, cmd);
      }
      if (state() != before) return;
      if (takeoff_.status() == ActionStatus::kSucceeded) {
        raise(E::kTakeoffDone, in, cmd);
      } else if (takeoff_.status() == ActionStatus::kFailed) {
        cmd.disarm();
        takeoff_stopped("takeoff: " + takeoff_.result(), in, cmd);
      } else if (in.armed && !in.playing) {
        battery_check(false);
      }
      return;
    }
    case S::kMission:
      mission_.step(in, cmd);
      if (!flights_.empty()) flights_.back().mission_s = mission_.mission_s();
      collect(mission_, in, cmd);
      if (state() == S::kMission) battery_check(true);
      return;
    case S::kLanding:
      landing_.set_camera_failing(health_.camera_failing());
      if (!run(landing_, "landing", E::kTouchdown, E::kLandingFailed, in, cmd))
        battery_check(false);
      return;
    case S::kRelanding:
      if (takeoff_.active()) {
        takeoff_.step(in, cmd);
        if (takeoff_.status() == ActionStatus::kSucceeded) {
          landing_.start(landing_goal(c_.params.charging.hop_height_m), in.t);
        } else if (takeoff_.status() == ActionStatus::kFailed) {
          raise(E::kLandingFailed, in, cmd);
        }
        return;
      }
      landing_.set_camera_failing(health_.camera_failing());
      run(landing_, "relanding", E::kTouchdown, E::kLandingFailed, in, cmd);
      return;
    case S::kEmergencyLanding:
      emergency_.step(in, cmd);
      if (emergency_.status() == ActionStatus::kSucceeded) raise(E::kTouchdown, in, cmd);
      return;
    case S::kEmergencyControl:
    case S::kAutopilotControl:
      if (!in.armed) raise(E::kTouchdown, in, cmd);
      return;
    case S::kCharging:
      charging_step(in, cmd);
      return;
    case S::kStandby:
      standby_step(in, cmd);
      return;
    case S::kIdle:
      if (end_requested_) {
        raise(E::kMissionEndCommand, in, cmd);
      } else if (battery_.known() || in.t.seconds() >= c_.params.battery.report_timeout_s) {
        // The campaign not started, or paused: no takeoff, but a short
        // charge is charged meanwhile.
        const bool charge_first =
            !battery_.known() || battery_.soc() < c_.params.battery.takeoff_soc;
        if (!paused_ || charge_first) go(E::kStart, in, cmd);
      }
      return;
    case S::kGrounded:
    case S::kLandedAway:
      if (end_requested_) raise(E::kMissionEndCommand, in, cmd);
      return;
    case S::kDone:
      return;
  }
}

}  // namespace aerie::autonomy
