#include "aerie/runtime/autopilot_sitl.hpp"

#include <chrono>
#include <cmath>

#include "aerie/control/land_detector.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/ekf_state_source.hpp"
#include "aerie/runtime/flight_stack.hpp"
#include "aerie/runtime/sitl_site.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::runtime {

using Eigen::Vector3d;
using mavlink::FlightMode;
using Clock = std::chrono::steady_clock;

namespace {

// The link's step: received and sent at the state rate, like PX4's
// onboard link streams its attitude and position.
constexpr double kLinkRateHz = 50.0;

// ArduCopter's GUIDED holds a position target with velocity that has not
// been renewed for this long, its velocity and acceleration dropped
// (mode_guided.cpp, GUIDED_POSVEL_TIMEOUT_MS).
constexpr double kGuidedTimeout_s = 3.0;

// The fixture's navigator: what the flight stack flies in each mode, as a
// reference it holds (the flight stack's guidance group asks at 20 Hz).
class FixtureNavigator {
 public:
  explicit FixtureNavigator(const AutopilotFixtureParams& p) : p_(p) {}

  /// Home is where it is armed; each arming begins its mode afresh.
  void armed_at(const msgs::StateEstimate& s) {
    home_ = s.p_WB;
    entry_.reset();
  }

  /// The reference for the commander's mode at `t` (none: stay at idle on
  /// the ground).
  std::optional<msgs::TrajectoryPoint> reference(Timestamp t, const autopilot::Commander& commander,
                                                 const msgs::StateEstimate& s, bool landed,
                                                 const std::optional<msgs::TrajectoryPoint>& sp) {
    const FlightMode mode = commander.mode();
    if (mode != mode_ || !entry_) {
      mode_ = mode;
      entry_ = s;
      entry_t_ = t;
      entry_landed_ = landed;
      returned_ = false;
    }
    msgs::TrajectoryPoint r;
    r.t = t;
    r.yaw = geometry::yaw_of(entry_->q_WB);
    switch (mode) {
      case FlightMode::kOffboard:
        if (commander.autopilot() == mavlink::Autopilot::kArduPilot)
          return guided(t, commander, sp);
        if (!sp) return std::nullopt;
        // On the ground, a setpoint that does not lift it leaves it at idle.
        if (landed && sp->p_WB.z() <= home_.z() + p_.liftoff_setpoint_m) return std::nullopt;
        r = *sp;
        r.t = t;
        return r;
      case FlightMode::kPosition:
      case FlightMode::kHold:
        if (landed) return std::nullopt;
        r.p_WB = entry_->p_WB;
        return r;
      case FlightMode::kLand:
        return descent(t, entry_->p_WB, entry_t_);
      case FlightMode::kReturn:
        return go_home(t, s, landed);
    }
    return std::nullopt;
  }

 private:
  // ArduCopter's GUIDED: on the ground (land complete) the motors idle
  // whatever it is told; a takeoff climbs straight up to its altitude until
  // a newer target takes over (a position target ends the takeoff
  // sub-mode); a target not renewed for kGuidedTimeout_s is held.
  std::optional<msgs::TrajectoryPoint> guided(Timestamp t, const autopilot::Commander& commander,
                                              const std::optional<msgs::TrajectoryPoint>& sp) {
    if (commander.on_ground()) return std::nullopt;
    const auto& takeoff = commander.takeoff();
    if (takeoff && (!sp || sp->t <= takeoff->t)) {
      msgs::TrajectoryPoint r;
      r.t = t;
      r.yaw = geometry::yaw_of(entry_->q_WB);
      const double climbed_m = p_.takeoff_speed_mps * (t - takeoff->t).seconds();
      r.p_WB = home_ + Vector3d(0, 0, std::min(climbed_m, takeoff->altitude_m));
      if (climbed_m < takeoff->altitude_m) r.v_WB.z() = p_.takeoff_speed_mps;
      return r;
    }
    if (!sp) return std::nullopt;
    msgs::TrajectoryPoint r = *sp;
    r.t = t;
    if ((t - sp->t).seconds() > kGuidedTimeout_s) {
      r.v_WB.setZero();
      r.a_WB.setZero();
      r.j_WB.setZero();
      r.s_WB.setZero();
    }
    return r;
  }

  // Straight down from `from`, begun at `since`, through the ground until
  // the commander disarms (a LAND asked for on the ground leaves it at idle).
  std::optional<msgs::TrajectoryPoint> descent(Timestamp t, const Vector3d& from,
                                               Timestamp since) const {
    if (entry_landed_) return std::nullopt;
    msgs::TrajectoryPoint r;
    r.t = t;
    r.yaw = geometry::yaw_of(entry_->q_WB);
    r.p_WB = from - Vector3d(0, 0, p_.land_speed_mps * (t - since).seconds());
    r.v_WB = Vector3d(0, 0, -p_.land_speed_mps);
    return r;
  }

  // RETURN: climb to the return altitude, fly home at it, land there.
  std::optional<msgs::TrajectoryPoint> go_home(Timestamp t, const msgs::StateEstimate& s,
                                               bool landed) {
    if (landed) return std::nullopt;
    const double z = std::max(entry_->p_WB.z(), home_.z() + p_.return_altitude_m);
    if (returned_) return descent(t, Vector3d(home_.x(), home_.y(), z), returned_at_);
    const Vector3d goal(home_.x(), home_.y(), z);
    const double flown_m = p_.return_speed_mps * (t - entry_t_).seconds();
    const Vector3d d = goal - entry_->p_WB;
    msgs::TrajectoryPoint r;
    r.t = t;
    r.yaw = geometry::yaw_of(entry_->q_WB);
    if (flown_m >= d.norm() && (s.p_WB - goal).norm() < p_.arrived_m) {
      returned_ = true;
      returned_at_ = t;
      r.p_WB = goal;
      return r;
    }
    r.p_WB = flown_m >= d.norm() ? goal : Vector3d(entry_->p_WB + d.normalized() * flown_m);
    return r;
  }

  AutopilotFixtureParams p_;
  FlightMode mode_ = FlightMode::kPosition;
  std::optional<msgs::StateEstimate> entry_;
  Timestamp entry_t_, returned_at_;
  Vector3d home_ = Vector3d::Zero();
  bool returned_ = false, entry_landed_ = false;
};

class AutopilotSitl {
 public:
  AutopilotSitl(const VehicleConfig& vehicle, const sim::Scenario& scenario,
                const AutopilotSitlOptions& options, const vision::TagBundle& bundle,
                std::unique_ptr<mavlink::UdpTransport> udp,
                std::unique_ptr<autopilot::CameraChannelServer> camera)
      : options_(options),
        scenario_(scenario),
        sim_(vehicle.sim, scenario, scheduler_),
        ekf_(sim_, estimator_params_for(scenario, vehicle.estimator),
             site_of(scenario, vehicle.sim.model)),
        stack_(vehicle.control, sim_, scheduler_, ekf_),
        commander_(options.commander),
        udp_(std::move(udp)),
        camera_(std::move(camera)),
        link_(*udp_, commander_, {}),
        navigator_(options.fixture) {
    sim_.attach_camera(vehicle.camera, bundle);
    stack_.set_pilot([this](Timestamp t) { pilot(t); });
    scheduler_.add("autopilot.link", Duration::period_of(kLinkRateHz),
                   [this](Timestamp t) { link_step(t); });
    rest_height_m_ = sim_.state().p_WB.z();
  }

  AutopilotSitlReport run() {
    wall_start_ = Clock::now();
    scheduler_.run_until(Timestamp::from_seconds(options_.duration_s));
    report_.sim_s = scheduler_.now().seconds();
    report_.wall_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
    if (sim_.crash()) report_.crash_reason = sim_.crash()->reason;
    report_.link = link_.stats();
    report_.parser = link_.parser().stats();
    report_.camera = camera_->stats();
    return std::move(report_);
  }

 private:
  [[nodiscard]] autopilot::Preflight preflight(Timestamp t) {
    const msgs::StateEstimate s = ekf_.estimate(t);
    if (!s.valid) return {false, "the estimator is not ready"};
    if (sim_.crash()) return {false, "the vehicle has crashed"};
    return {true, ""};
  }

  // The flight controller's part, at the guidance rate: the commander's
  // failsafes, then what the mode asks the flight stack to fly.
  void pilot(Timestamp t) {
    const msgs::StateEstimate s = stack_.state_source().estimate(t);
    const ControlStatus c = stack_.control().status();
    landed_ = !c.armed || land_detector_.update(1.0 / kGuidanceRateHz, s, home_z_m_, c.thrust_mps2,
                                                c.hover_thrust_mps2);
    commander_.update(t, landed_);
    if (!commander_.armed()) {
      if (c.armed) stack_.disarm();
      loops_on_ = false;
      return;
    }
    if (!c.armed) {  // just armed: idle, home here
      stack_.arm_idle();
      home_z_m_ = s.p_WB.z();
      navigator_.armed_at(s);
      land_detector_.reset();
    }
    if (!s.valid && loops_on_ && !c.emergency) {
      stack_.control().engage_emergency_landing(t, home_z_m_);
      return;
    }
    const auto ref = navigator_.reference(t, commander_, s, landed_, link_.setpoint());
    if (!ref) return;
    if (!loops_on_) {
      stack_.arm(t);
      loops_on_ = true;
    }
    stack_.hold_reference(*ref);
  }

  // The link at its rate: paced against the wall clock (the wait is spent
  // listening), what arrived handed on, the telemetry and camera frames out.
  void link_step(Timestamp t) {
    const autopilot::Preflight pre = preflight(t);
    const double yaw = geometry::yaw_of(stack_.state().q_WB);
    if (options_.realtime > 0.0) {
      const auto due =
          wall_start_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(t.seconds() / options_.realtime));
      const double lag_s = std::chrono::duration<double>(Clock::now() - due).count();
      report_.max_lag_s = std::max(report_.max_lag_s, lag_s);
      link_.receive(t, pre, yaw, 0);
      for (auto now = Clock::now(); now < due; now = Clock::now()) {
        const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(due - now);
        link_.receive(t, pre, yaw, static_cast<int>(std::max<int64_t>(1, wait.count())));
      }
    } else {
      link_.receive(t, pre, yaw, 0);
    }
    autopilot::AutopilotTelemetry tm;
    tm.estimate = stack_.state();
    tm.landed = landed_;
    tm.imu = stack_.state_source().latest_imu();
    for (const msgs::BatteryStatus& b : sim_.take_battery(t)) battery_ = b;
    for (const msgs::ChargerStatus& c : sim_.take_charger(t)) charger_ = c;
    if (battery_) {
      tm.battery_v = battery_->voltage_v;
      tm.battery_a = battery_->current_a;
    }
    tm.charging = charger_ && (charger_->state == msgs::ChargerState::kConstantCurrent ||
                               charger_->state == msgs::ChargerState::kConstantVoltage);
    for (autopilot::CommanderEvent& e : link_.send_due(t, tm)) {
      if (options_.on_event) options_.on_event(e);
      report_.events.push_back(std::move(e));
    }
    camera_->service();
    sim_.set_camera(camera_->connected());
    for (const msgs::CameraFrame& f : sim_.take_camera(t)) camera_->send(f);
    score();
    if (sim_.crash() || (options_.stop_requested && options_.stop_requested())) {
      report_.interrupted = !sim_.crash();
      scheduler_.request_stop();
    }
  }

  // Touchdowns from the truth: a rest after a liftoff, on the pad or not.
  void score() {
    const bool up = !sim_.resting() && sim_.state().p_WB.z() > rest_height_m_ + 0.1;
    if (up && !airborne_) {
      airborne_ = true;
      ++report_.liftoffs;
    } else if (airborne_ && sim_.resting()) {
      airborne_ = false;
      ++report_.touchdowns;
      if (scenario_.pad.contains(sim_.state().p_WB)) ++report_.touchdowns_on_pad;
    }
  }

  const AutopilotSitlOptions& options_;
  const sim::Scenario& scenario_;
  Scheduler scheduler_;
  sim::Simulator sim_;
  EkfStateSource ekf_;
  FlightStack stack_;
  autopilot::Commander commander_;
  std::unique_ptr<mavlink::UdpTransport> udp_;
  std::unique_ptr<autopilot::CameraChannelServer> camera_;
  autopilot::AutopilotLink link_;
  FixtureNavigator navigator_;
  control::LandDetector land_detector_;
  Clock::time_point wall_start_;
  std::optional<msgs::BatteryStatus> battery_;
  std::optional<msgs::ChargerStatus> charger_;
  double home_z_m_ = 0.0, rest_height_m_ = 0.0;
  bool landed_ = true, loops_on_ = false, airborne_ = false;
  AutopilotSitlReport report_;
};

}  // namespace

Result<AutopilotSitlReport> run_autopilot_sitl(const VehicleConfig& vehicle,
                                               const sim::Scenario& scenario,
                                               const AutopilotSitlOptions& options) {
  if (!(options.realtime >= 0.0) || !std::isfinite(options.realtime))
    return Error{"--realtime must be a number of 0 or more (0: as fast as it goes)"};
  auto bundle = vision::load_bundle_file(scenario.bundle_path);
  if (!bundle) return bundle.error();
  mavlink::LinkAddress at = options.address;
  if (at.kind == mavlink::LinkAddress::Kind::kSerial)
    return Error{"--autopilot: the simulated autopilot listens on UDP (udp://HOST:PORT)"};
  at.kind = mavlink::LinkAddress::Kind::kUdpIn;  // an autopilot listens where it is told
  auto udp = mavlink::UdpTransport::open(at);
  if (!udp) return udp.error();
  const uint16_t port = (*udp)->local_port();
  auto camera = autopilot::CameraChannelServer::listen(at.host, port);
  if (!camera) return camera.error();
  AutopilotSitl run(vehicle, scenario, options, *bundle, std::move(udp).value(),
                    std::move(camera).value());
  // Told once the vehicle is built: from here on it answers.
  if (options.on_listening) options.on_listening(port);
  return run.run();
}

}  // namespace aerie::runtime
