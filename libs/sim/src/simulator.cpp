#include "aerie/sim/simulator.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "aerie/vision/gray_image.hpp"

namespace aerie::sim {

using Eigen::Vector3d;
using geometry::kGravity;
using params::Bounds;

namespace {

// A vehicle is at rest when its motors are off and it has stopped moving on
// all four feet.
constexpr double kRestSpeed = 0.01;      // [m/s]
constexpr double kRestRate = 0.01;       // [rad/s]
constexpr double kRestRotorSpeed = 1.0;  // [rad/s]
// A liftoff (what `after_liftoff` faults count from): B this high above the
// ground plane after a rest.
constexpr double kLiftoffHeight = 1.0;  // [m]

ImuParams scaled(ImuParams p, double k) {
  p.noise_scale = k;
  return p;
}
GpsParams scaled(GpsParams p, double k) {
  p.noise_scale = k;
  return p;
}
BaroParams scaled(BaroParams p, double k) {
  p.noise_scale = k;
  return p;
}
MagParams scaled(MagParams p, double k) {
  p.noise_scale = k;
  return p;
}

}  // namespace

SimVehicle SimVehicle::read(const params::Reader& root) {
  SimVehicle v;
  v.model = read_vehicle_model(root);
  v.battery = BatteryParams::read(root.section("battery"));
  v.charger = ChargerParams::read(root.section("charger"));
  const params::Reader av = root.section("avionics");
  v.avionics_power_w = av.number("power_w", Bounds::non_negative());
  av.finish();
  v.sensors = SensorSuiteParams::read(root.section("sensors"));
  const params::Reader cam = root.section("camera");
  v.camera_file = cam.text("file");
  v.camera_id = cam.text_or("camera_id", "cam0");
  v.camera_sensor = CameraSensorParams::read(cam.section("sensor"));
  cam.finish();
  return v;
}

BodyState Simulator::resting_on_pad(const VehicleModel& m, const PadParams& pad, double gravity) {
  BodyState s;
  double lowest = 0.0;
  for (const auto& f : m.feet_B) lowest = std::min(lowest, f.z());
  const double sag = m.mass_kg * gravity / (4.0 * m.contact_stiffness_npm);
  s.p_WB = Vector3d(pad.x_m, pad.y_m, -lowest - sag);
  s.q_WB = geometry::quat_from_yaw(pad.yaw_rad);
  return s;
}

namespace {

// The seed of a resumed run's random streams: the scenario's, mixed with the
// resume's salt (splitmix64's finaliser) so nearby salts give unrelated streams.
uint64_t stream_seed(uint64_t seed, const std::optional<SimRestart>& restart) {
  if (!restart) return seed;
  uint64_t z = seed ^ (restart->stream_salt + 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Simulator::Simulator(const SimVehicle& vehicle, const Scenario& scenario, Scheduler& scheduler,
                     SimTiming timing, const std::optional<SimRestart>& restart)
    : vehicle_(vehicle),
      scenario_(scenario),
      scheduler_(scheduler),
      timing_(timing),
      dynamics_(vehicle.model, kGravity),
      faults_(scenario.faults),
      rng_(stream_seed(scenario.seed, restart)),
      wind_(scenario.wind, rng_.derive("wind")),
      battery_(vehicle.battery, scenario.initial_soc),
      imu_(scaled(vehicle.sensors.imu, scenario.imu_noise_scale), rng_.derive("imu")),
      gps_(scaled(vehicle.sensors.gps, scenario.gps_noise_scale), rng_.derive("gps")),
      baro_(scaled(vehicle.sensors.baro, scenario.baro_noise_scale), rng_.derive("baro")),
      mag_(scaled(vehicle.sensors.mag, scenario.mag_noise_scale), rng_.derive("mag")),
      dust_rng_(rng_.derive("dust")),
      power_rng_(rng_.derive("power")),
      local_(scenario.origin.lat_deg, scenario.origin.lon_deg, scenario.origin.alt_m),
      field_W_(scenario.magnetic_field.field_W()),
      state_(restart ? restart->rest : resting_on_pad(vehicle.model, scenario.pad, kGravity)),
      one_shot_done_(scenario.faults.size(), false) {
  fault_rng_ = rng_.derive("faults");
  const Timestamp start = scheduler.now();
  if (restart) wind_.resume_at(start.seconds(), restart->wind_direction_rad);
  last_physics_ = start;
  // The vehicle starts at rest on the pad; contact is established as on any landing.
  enter_rest(start);
  const auto& s = vehicle_.sensors;
  physics_task_ = scheduler.add(
      "sim.physics", timing_.resting, [this](Timestamp t) { physics_tick(t); }, start);
  nav_tasks_[0] = scheduler.add(
      "sim.imu", Duration::period_of(s.imu.rate_hz), [this](Timestamp t) { imu_tick(t); }, start);
  nav_tasks_[1] = scheduler.add(
      "sim.gps", Duration::period_of(s.gps.rate_hz), [this](Timestamp t) { gps_tick(t); }, start);
  nav_tasks_[2] = scheduler.add(
      "sim.baro", Duration::period_of(s.baro.rate_hz), [this](Timestamp t) { baro_tick(t); },
      start);
  nav_tasks_[3] = scheduler.add(
      "sim.mag", Duration::period_of(s.mag.rate_hz), [this](Timestamp t) { mag_tick(t); }, start);
  scheduler.add(
      "sim.rpm", Duration::period_of(s.rpm.rate_hz), [this](Timestamp t) { rpm_tick(t); }, start);
  scheduler.add(
      "sim.power", Duration::period_of(s.power.rate_hz), [this](Timestamp t) { power_tick(t); },
      start);
  scheduler.add(
      "sim.charger", timing_.charger, [this](Timestamp t) { charger_tick(t); }, start);
  tasks_registered_ = true;
}

void Simulator::command(const msgs::MotorCommand& cmd) {
  command_ = cmd;
  if (resting_ && !crash_ && !cmd.motors_off()) {
    const Timestamp now = scheduler_.now();
    rest_update((now - last_physics_).seconds());
    last_physics_ = now;
    resting_ = false;
    charging_contact_ = false;
    charger_state_ = msgs::ChargerState::kDisconnected;
    scheduler_.set_period(physics_task_, timing_.physics);
    scheduler_.wake(physics_task_, now + timing_.physics);
  }
}

void Simulator::attach_camera(const vision::CameraConfig& camera, const vision::TagBundle& bundle) {
  auto family = vision::TagFamily::create(bundle.family);
  if (!family) return;  // the bundle loader already rejects unknown families
  camera_ = camera;
  scene_ = std::make_unique<GroundScene>(bundle, **family, scenario_.pad, scenario_.seed);
  renderer_ = std::make_unique<CameraRenderer>(camera.model, *scene_, vehicle_.camera_sensor,
                                               rng_.derive("camera"));
  illumination_rng_ = rng_.derive("illumination");
  camera_task_ = scheduler_.add(
      "sim.camera", Duration::period_of(camera.rate_hz), [this](Timestamp t) { camera_tick(t); },
      scheduler_.now());
  scheduler_.set_enabled(*camera_task_, false);
}

void Simulator::set_camera(bool on) {
  if (camera_task_) scheduler_.set_enabled(*camera_task_, on);
}

void Simulator::camera_tick(Timestamp t) {
  const double period = 1.0 / camera_->rate_hz;
  // Passing clouds: a random walk of the log illumination.
  log_illumination_ += scenario_.illumination_walk * std::sqrt(period) * illumination_rng_.normal();
  log_illumination_ = std::clamp(log_illumination_, -3.0, 1.0);
  double illumination = scenario_.illumination * std::exp(log_illumination_);
  if (const Fault* f = faults_.active(FaultType::kCameraExposure, t)) illumination *= f->value;
  // Camera poses at shutter open and close, from the body's motion.
  const double half = 0.5 * renderer_->exposure_s();
  auto at = [&](double dt) {
    const geometry::Pose moved{(state_.q_WB * geometry::quat_exp(state_.w_WB_B * dt)).normalized(),
                               state_.p_WB + state_.v_WB * dt};
    return moved * camera_->T_BC;
  };
  msgs::CameraFrame frame;
  frame.t = t;
  frame.exposure_s = renderer_->exposure_s();
  frame.gain = renderer_->gain();
  frame.image = vision::gray_image_of(renderer_->render(at(-half), at(half), illumination));
  if (dropped(SensorId::kCamera, t)) return;
  camera_out_.push(t + Duration::seconds(camera_->latency_s), std::move(frame));
}

void Simulator::attach_payload(const ThermalCameraParams& camera) {
  ThermalFieldParams field;
  field.seed = scenario_.seed;  // the site's ground, the same for every run of the seed
  thermal_ = std::make_unique<ThermalCamera>(camera, field, rng_.derive("thermal"));
  thermal_task_ = scheduler_.add(
      "sim.thermal", Duration::period_of(camera.rate_hz), [this](Timestamp t) { thermal_tick(t); },
      scheduler_.now());
  scheduler_.set_enabled(*thermal_task_, false);
}

void Simulator::set_payload(bool on) {
  if (thermal_task_) scheduler_.set_enabled(*thermal_task_, on);
}

void Simulator::thermal_tick(Timestamp t) {
  thermal_out_.push(t, thermal_->capture(t, geometry::Pose{state_.q_WB, state_.p_WB}));
}

void Simulator::set_navigation_sensors(bool on) {
  if (on == nav_sensors_on_) return;
  nav_sensors_on_ = on;
  for (const auto id : nav_tasks_) scheduler_.set_enabled(id, on);
}

DynamicsInput Simulator::input() const {
  DynamicsInput in;
  const VehicleModel& m = vehicle_.model;
  // Open-loop ESCs: the achievable speed scales with the battery voltage.
  const double max_speed = m.max_speed_radps * battery_.terminal_voltage() / m.nominal_voltage_v;
  for (int i = 0; i < 4; ++i) {
    // A flat pack: the ESCs' low-voltage cut stops every motor.
    double target = battery_cut_ ? 0.0 : std::clamp(command_.rotor_speed_radps[i], 0.0, max_speed);
    for (const Fault& f : faults_.faults()) {
      if (f.motor != i || !f.active(last_physics_)) continue;
      if (f.type == FaultType::kMotorDegradation) target *= f.value;
      if (f.type == FaultType::kMotorThrustLoss) in.thrust_scale[i] *= 1.0 - f.value;
    }
    in.rotor_target_radps[i] = target;
  }
  in.wind_W = wind_.velocity_W();
  return in;
}

BodyRates Simulator::rates() const {
  if (resting_ || crash_)
    return BodyRates{Vector3d::Zero(),
                     Vector3d::Zero(),
                     {},
                     Vector3d(0, 0, vehicle_.model.mass_kg * kGravity),
                     4};
  return dynamics_.rates(state_, input());
}

void Simulator::apply_faults(Timestamp t) {
  for (size_t i = 0; i < faults_.faults().size(); ++i) {
    const Fault& f = faults_.faults()[i];
    if (f.type == FaultType::kBatteryCapacityLoss && !one_shot_done_[i] &&
        t.seconds() >= f.start_s()) {
      battery_.lose_capacity(f.value);
      one_shot_done_[i] = true;
    }
  }
  const Fault* resistance = faults_.active(FaultType::kBatteryResistance, t);
  battery_.set_added_resistance(resistance ? resistance->value : 0.0);
  const Fault* drain = faults_.active(FaultType::kPowerDrain, t);
  drain_w_ = drain ? drain->value : 0.0;
  const Fault* gust = faults_.active(FaultType::kWindGust, t);
  wind_.set_gust(gust ? gust->vector : Vector3d::Zero());
}

void Simulator::physics_tick(Timestamp t) {
  const double dt = (t - last_physics_).seconds();
  last_physics_ = t;
  if (dt <= 0.0) return;
  apply_faults(t);
  wind_.step(dt);
  if (resting_ || crash_) {
    rest_update(dt);
    return;
  }
  flight_update(t, dt);
}

void Simulator::rest_update(double dt) {
  if (dt <= 0.0) return;
  if (charging_contact_ && charger_state_ != msgs::ChargerState::kFull) {
    charger_state_ = battery_.charge(vehicle_.charger, dt);
  } else if (charging_contact_) {
    battery_.rest(dt);  // full: the charger powers the avionics and waits
  } else {
    battery_.discharge(vehicle_.avionics_power_w + drain_w_, dt);
  }
}

void Simulator::flight_update(Timestamp t, double dt) {
  const DynamicsInput in = input();
  dynamics_.step(state_, in, dt);
  for (int i = 0; i < 4; ++i) {
    revolutions_[i] += state_.rotor_speed_radps[i] * dt / (2.0 * geometry::kPi);
  }
  const BodyRates r = dynamics_.rates(state_, in);
  const double power = dynamics_.rotor_power_w(state_, r) / vehicle_.model.motor_efficiency +
                       vehicle_.avionics_power_w + drain_w_;
  battery_.discharge(power, dt);
  // A flat pack stops the motors. (Multirotor ESCs run with their
  // low-voltage cut off -- a sagging pack must not drop the vehicle -- so it
  // is the charge, not the terminal voltage under load, that ends flight.)
  if (battery_.state_of_charge() <= 0.0) battery_cut_ = true;
  if (!lifted_off_ && state_.p_WB.z() > kLiftoffHeight) {
    lifted_off_ = true;
    faults_.on_liftoff(++liftoffs_, t);
  }
  check_contact(t);
  if (crash_) return;
  bool still = command_.motors_off() && state_.v_WB.norm() < kRestSpeed &&
               state_.w_WB_B.norm() < kRestRate && r.feet_in_contact == 4;
  for (const double w : state_.rotor_speed_radps) still = still && w < kRestRotorSpeed;
  if (still) enter_rest(t);
}

void Simulator::check_contact(Timestamp t) {
  const VehicleModel& m = vehicle_.model;
  const Eigen::Matrix3d R = state_.q_WB.toRotationMatrix();
  bool any = false;
  for (int i = 0; i < 4; ++i) {
    const Vector3d p_foot = state_.p_WB + R * m.feet_B[i];
    const bool touching = p_foot.z() < 0.0;
    if (touching && !foot_contact_[i]) {
      const Vector3d v_foot = state_.v_WB + R * state_.w_WB_B.cross(m.feet_B[i]);
      const double speed = -v_foot.z();
      if (speed > m.crash_impact_mps) {
        crash_ = CrashReport{t, "hard impact", speed, state_.p_WB};
      }
    }
    foot_contact_[i] = touching;
    any = any || touching;
  }
  if (!crash_ && any && geometry::tilt_of(state_.q_WB) > m.crash_tilt_rad) {
    crash_ = CrashReport{t, "tipped over", state_.v_WB.norm(), state_.p_WB};
  }
  for (const Rotor& rotor : m.rotors) {
    if (!crash_ && (state_.p_WB + R * rotor.p_B).z() < 0.0) {
      crash_ = CrashReport{t, "airframe hit the ground", state_.v_WB.norm(), state_.p_WB};
    }
  }
  if (crash_) {
    // A crashed vehicle stays where it fell; its motors are cut.
    state_.v_WB.setZero();
    state_.w_WB_B.setZero();
    state_.rotor_speed_radps = {};
    scheduler_.set_period(physics_task_, timing_.resting);
  }
}

void Simulator::enter_rest(Timestamp t) {
  resting_ = true;
  battery_cut_ = false;
  lifted_off_ = false;
  rest_count_ += t > Timestamp{} ? 1 : 0;
  state_.v_WB.setZero();
  state_.w_WB_B.setZero();
  state_.rotor_speed_radps = {};
  const Eigen::Matrix3d R = state_.q_WB.toRotationMatrix();
  bool on_pad = true;
  for (const auto& f : vehicle_.model.feet_B)
    on_pad = on_pad && scenario_.pad.contains(state_.p_WB + R * f);
  // Dust on the pad: each landing makes contact only with probability 1 - p.
  const bool dusty = on_pad && dust_rng_.bernoulli(scenario_.pad.dust_probability);
  charging_contact_ = on_pad && !dusty;
  charger_state_ =
      charging_contact_ ? msgs::ChargerState::kConstantCurrent : msgs::ChargerState::kDisconnected;
  if (tasks_registered_) scheduler_.set_period(physics_task_, timing_.resting);
}

bool Simulator::dropped(SensorId id, Timestamp t) const {
  return faults_.active(FaultType::kSensorDropout, id, t) != nullptr;
}

bool Simulator::stuck(SensorId id, Timestamp t) const {
  return faults_.active(FaultType::kSensorStuck, id, t) != nullptr;
}

template <class T>
void Simulator::deliver(SensorId id, T sample, std::optional<T>& last, Outbox<T>& out,
                        double latency_s) {
  const Timestamp t = sample.t;
  if (dropped(id, t)) return;
  if (stuck(id, t) && last) {
    sample = *last;  // the sensor repeats its last output
    sample.t = t;
  }
  last = sample;
  out.push(t + Duration::seconds(latency_s), sample);
}

void Simulator::imu_tick(Timestamp t) {
  const BodyRates r = rates();
  msgs::ImuSample s =
      imu_.sample(t, state_.w_WB_B,
                  resting_ || crash_ ? Vector3d(state_.q_WB.conjugate() * Vector3d(0, 0, kGravity))
                                     : dynamics_.specific_force_B(state_, r));
  if (const Fault* f = faults_.active(FaultType::kImuBiasJump, t)) {
    s.f_B += f->vector;
    s.w_B += f->gyro_jump_radps;
  }
  if (const Fault* f = faults_.active(FaultType::kImuVibration, t)) {
    s.f_B += f->value * Vector3d(fault_rng_.normal(), fault_rng_.normal(), fault_rng_.normal());
    s.w_B +=
        f->gyro_rms_radps * Vector3d(fault_rng_.normal(), fault_rng_.normal(), fault_rng_.normal());
  }
  deliver(SensorId::kImu, s, last_imu_, imu_out_, vehicle_.sensors.imu.latency_s);
}

void Simulator::gps_tick(Timestamp t) {
  const GpsParams& p = vehicle_.sensors.gps;
  const Eigen::Matrix3d R = state_.q_WB.toRotationMatrix();
  Vector3d p_ant = state_.p_WB + R * p.antenna_B + gps_.next_position_error(1.0 / p.rate_hz);
  const Vector3d v_ant =
      state_.v_WB + R * state_.w_WB_B.cross(p.antenna_B) + gps_.next_velocity_error();
  msgs::GpsFix fix;
  fix.t = t;
  if (const Fault* glitch = faults_.active(FaultType::kGpsGlitch, t)) p_ant += glitch->vector;
  if (const Fault* f = faults_.active(FaultType::kGpsMultipath, t)) {
    // Jumps start as a Poisson process and last an exponential time.
    const double dt = 1.0 / p.rate_hz;
    if (t.seconds() >= multipath_until_s_) {
      multipath_W_.setZero();
      if (fault_rng_.bernoulli(dt / f->interval_s)) {
        const double a = fault_rng_.uniform(0.0, 2.0 * geometry::kPi);
        multipath_W_ = f->value * Vector3d(std::cos(a), std::sin(a), 0.0);
        multipath_until_s_ = t.seconds() - f->length_s * std::log(1.0 - fault_rng_.uniform());
      }
    }
    p_ant += multipath_W_;
  }
  if (faults_.active(FaultType::kGpsOutage, t) == nullptr) {
    fix.fix = msgs::GpsFixType::kFix3d;
    local_.Reverse(p_ant.x(), p_ant.y(), p_ant.z(), fix.lat_deg, fix.lon_deg, fix.alt_m);
    fix.v_W = v_ant;
    const double k = gps_.params().noise_scale;
    fix.h_acc_m = k * std::hypot(p.white_h_m, p.drift_h_m);
    fix.v_acc_m = k * std::hypot(p.white_v_m, p.drift_v_m);
    fix.vel_acc_mps = k * p.velocity_noise_mps;
  }
  deliver(SensorId::kGps, fix, last_gps_, gps_out_, p.latency_s);
}

void Simulator::baro_tick(Timestamp t) {
  const BaroParams& p = vehicle_.sensors.baro;
  double drift_m = 0.0;
  if (const Fault* f = faults_.active(FaultType::kBaroDrift, t)) {
    drift_m = f->value * (t.seconds() - f->start_s());
  }
  const msgs::BaroSample s =
      baro_.sample(t, scenario_.origin.alt_m + state_.p_WB.z() + drift_m, 1.0 / p.rate_hz);
  deliver(SensorId::kBaro, s, last_baro_, baro_out_, p.latency_s);
}

void Simulator::mag_tick(Timestamp t) {
  Vector3d field = field_W_;
  if (const Fault* f = faults_.active(FaultType::kMagDisturbance, t)) field += f->vector;
  const msgs::MagSample s = mag_.sample(t, state_.q_WB.conjugate() * field);
  deliver(SensorId::kMag, s, last_mag_, mag_out_, vehicle_.sensors.mag.latency_s);
}

void Simulator::rpm_tick(Timestamp t) {
  // Back-EMF zero crossings: 2 per pole pair per revolution, counted over the window.
  const double window = 1.0 / vehicle_.sensors.rpm.rate_hz;
  const double per_rev = 2.0 * vehicle_.model.pole_pairs;
  msgs::RpmSample s;
  s.t = t;
  for (int i = 0; i < 4; ++i) {
    const double crossings =
        std::floor(per_rev * revolutions_[i]) - std::floor(per_rev * revolutions_at_rpm_[i]);
    s.rpm[i] = crossings / per_rev / window * 60.0;
    revolutions_at_rpm_[i] = revolutions_[i];
  }
  if (dropped(SensorId::kRpm, t)) return;
  rpm_out_.push(t, s);
}

void Simulator::power_tick(Timestamp t) {
  if (dropped(SensorId::kPower, t)) return;
  const PowerSensorParams& p = vehicle_.sensors.power;
  msgs::BatteryStatus s;
  s.t = t;
  s.voltage_v = battery_.terminal_voltage() + p.voltage_noise_v * power_rng_.normal();
  s.current_a = battery_.current() + p.current_noise_a * power_rng_.normal();
  battery_out_.push(t, s);
}

void Simulator::charger_tick(Timestamp t) {
  msgs::ChargerStatus s;
  s.t = t;
  s.state = charger_state_;
  const bool charging = charger_state_ == msgs::ChargerState::kConstantCurrent ||
                        charger_state_ == msgs::ChargerState::kConstantVoltage;
  s.current_a = charging ? -battery_.current() : 0.0;
  s.voltage_v = charging_contact_ ? battery_.terminal_voltage() : 0.0;
  charger_out_.push(t, s);
}

}  // namespace aerie::sim
