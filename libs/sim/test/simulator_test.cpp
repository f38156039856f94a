#include "aerie/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "aerie/vision/gray_image.hpp"
#include "sim_test_support.hpp"

namespace {

using aerie::Duration;
using aerie::Scheduler;
using aerie::Timestamp;
using aerie::msgs::MotorCommand;
using aerie::sim::Simulator;
using Eigen::Vector3d;
namespace st = aerie::sim::testing;

MotorCommand all(double w) {
  MotorCommand c;
  c.rotor_speed_radps = {w, w, w, w};
  return c;
}

// Drops the vehicle from `height` above the pad at (x, y) in the pad frame.
struct Drop {
  Scheduler sched;
  std::unique_ptr<Simulator> sim;
  Drop(double x, double y, double height, double pad_yaw_deg = 0.0) {
    auto sc = st::default_scenario({"pad.yaw_deg=" + std::to_string(pad_yaw_deg)});
    sim = std::make_unique<Simulator>(st::default_vehicle(), sc, sched);
    // Lift off the pad with full thrust, then cut the motors high enough.
    const double c = std::cos(sc.pad.yaw_rad), s = std::sin(sc.pad.yaw_rad);
    (void)c;
    (void)s;
    auto& state = const_cast<aerie::sim::BodyState&>(sim->state());
    sim->command(all(100.0));  // wake (rotors barely turn)
    state.p_WB += Vector3d(c * x - s * y, s * x + c * y, height);
    sim->command(all(0.0));
  }
  void run(double seconds) { sched.run_until(sched.now() + Duration::seconds(seconds)); }
};

TEST(Simulator, StartsRestingOnThePadWithChargerContact) {
  Scheduler sched;
  Simulator sim(st::default_vehicle(), st::default_scenario({"initial_soc=0.5"}), sched);
  sched.run_until(Timestamp::from_seconds(60.0));
  EXPECT_TRUE(sim.resting());
  EXPECT_TRUE(sim.charging_contact());
  EXPECT_EQ(sim.charger_state(), aerie::msgs::ChargerState::kConstantCurrent);
  EXPECT_GT(sim.battery().state_of_charge(), 0.5);
  const auto chg = sim.take_charger(sched.now());
  ASSERT_FALSE(chg.empty());
  EXPECT_NEAR(chg.back().current_a, st::default_vehicle().charger.current_a, 1e-9);
  // A minute at rest costs ~60 physics steps, not 60000.
  EXPECT_LT(sched.runs(0), 100u);
}

TEST(Simulator, PadContactOnlyInsideTheChargingSurface) {
  // Feet are at +-0.15 m: the centre may be up to 0.30 m off the pad centre.
  for (const auto& [x, y, inside] : {std::tuple{0.0, 0.0, true},
                                     {0.28, 0.0, true},
                                     {0.0, -0.28, true},
                                     {0.33, 0.0, false},
                                     {0.2, 0.35, false}}) {
    for (double yaw : {0.0, 30.0}) {
      Drop d(x, y, 0.15, yaw);
      d.run(5.0);
      ASSERT_TRUE(d.sim->resting()) << x << "," << y;
      EXPECT_FALSE(d.sim->crash().has_value());
      EXPECT_EQ(d.sim->charging_contact(), inside) << x << "," << y << " yaw " << yaw;
    }
  }
}

TEST(Simulator, AHardDropIsACrash) {
  Drop soft(0, 0, 0.15);
  soft.run(5.0);
  EXPECT_FALSE(soft.sim->crash().has_value());
  Drop hard(0, 0, 2.0);
  hard.run(5.0);
  ASSERT_TRUE(hard.sim->crash().has_value());
  EXPECT_EQ(hard.sim->crash()->reason, "hard impact");
  EXPECT_NEAR(hard.sim->crash()->speed_mps, std::sqrt(2 * 9.80665 * 2.0), 0.3);
}

// Runs a scripted open-loop flight and collects every sensor sample.
struct Recording {
  std::vector<aerie::msgs::ImuSample> imu;
  std::vector<aerie::msgs::GpsFix> gps;
  std::vector<aerie::msgs::BaroSample> baro;
  std::vector<aerie::msgs::MagSample> mag;
  std::vector<aerie::msgs::RpmSample> rpm;
  aerie::sim::BodyState final_state;
  double soc = 0.0;
  double max_height = 0.0;
};

// The script: motors off for 1 s, a climb, then a gentle descent with a brief
// pitch nudge; or, with `spin_only`, the rotors turning slowly on the ground (as
// in the pre-flight motor check).
Recording record(const std::vector<std::string>& overrides, bool spin_only = false,
                 double seconds = 6.0) {
  Scheduler sched;
  auto sc = st::default_scenario(overrides);
  Simulator sim(st::default_vehicle(), sc, sched);
  Recording r;
  const double hover = st::default_vehicle().model.hover_speed_radps(9.80665);
  sched.add("script", Duration::milliseconds(5), [&](Timestamp t) {
    const double s = t.seconds();
    MotorCommand c = all(s < 1.0 ? 0.0 : s < 3.0 ? hover * 1.08 : hover * 0.99);
    c.rotor_speed_radps[0] *= s > 4.0 && s < 4.2 ? 1.002 : 1.0;  // a little pitch
    if (spin_only) c = all(s < 1.0 ? 0.0 : 150.0);
    sim.command(c);
    for (auto& x : sim.take_imu(t)) r.imu.push_back(x);
    for (auto& x : sim.take_gps(t)) r.gps.push_back(x);
    for (auto& x : sim.take_baro(t)) r.baro.push_back(x);
    for (auto& x : sim.take_mag(t)) r.mag.push_back(x);
    for (auto& x : sim.take_rpm(t)) r.rpm.push_back(x);
    r.max_height = std::max(r.max_height, sim.state().p_WB.z());
  });
  sched.run_until(Timestamp::from_seconds(seconds));
  r.final_state = sim.state();
  r.soc = sim.battery().state_of_charge();
  return r;
}

// Field-by-field exact comparison (no tolerance): bit-identical doubles.
bool same(const aerie::msgs::ImuSample& a, const aerie::msgs::ImuSample& b) {
  return a.t == b.t && a.w_B == b.w_B && a.f_B == b.f_B;
}
bool same(const aerie::msgs::GpsFix& a, const aerie::msgs::GpsFix& b) {
  return a.t == b.t && a.fix == b.fix && a.lat_deg == b.lat_deg && a.lon_deg == b.lon_deg &&
         a.alt_m == b.alt_m && a.v_W == b.v_W;
}
bool same(const aerie::msgs::BaroSample& a, const aerie::msgs::BaroSample& b) {
  return a.t == b.t && a.pressure_pa == b.pressure_pa;
}
bool same(const aerie::msgs::MagSample& a, const aerie::msgs::MagSample& b) {
  return a.t == b.t && a.m_B_uT == b.m_B_uT;
}
bool same(const aerie::msgs::RpmSample& a, const aerie::msgs::RpmSample& b) {
  return a.t == b.t && a.rpm == b.rpm;
}
bool same(const aerie::sim::BodyState& a, const aerie::sim::BodyState& b) {
  return a.p_WB == b.p_WB && a.v_WB == b.v_WB && a.q_WB.coeffs() == b.q_WB.coeffs() &&
         a.w_WB_B == b.w_WB_B && a.rotor_speed_radps == b.rotor_speed_radps;
}
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!same(a[i], b[i])) return false;
  }
  return true;
}

TEST(Simulator, SameSeedIsBitIdenticalAndSeedsDiffer) {
  const auto a = record({"seed=7", "wind.mean_kmh=20", "wind.turbulence=1"});
  const auto b = record({"seed=7", "wind.mean_kmh=20", "wind.turbulence=1"});
  const auto c = record({"seed=8", "wind.mean_kmh=20", "wind.turbulence=1"});
  ASSERT_GT(a.imu.size(), 1000u);
  ASSERT_GT(a.gps.size(), 50u);
  EXPECT_TRUE(same_bits(a.imu, b.imu));
  EXPECT_TRUE(same_bits(a.gps, b.gps));
  EXPECT_TRUE(same_bits(a.baro, b.baro));
  EXPECT_TRUE(same_bits(a.mag, b.mag));
  EXPECT_TRUE(same_bits(a.rpm, b.rpm));
  EXPECT_TRUE(same(a.final_state, b.final_state));
  EXPECT_FALSE(same_bits(a.imu, c.imu));
  EXPECT_NE(a.final_state.p_WB.x(), c.final_state.p_WB.x());
  EXPECT_GT(a.max_height, 0.25);  // it flew (open loop, so the wind soon upsets it)
}

TEST(Simulator, SensorsReportTheTruthWithinTheirNoise) {
  const auto r = record({"seed=3"});
  // At rest on the pad the accelerometer reads +g up.
  EXPECT_NEAR(r.imu[10].f_B.z(), 9.80665, 0.5);
  // GPS samples are stamped at their sample time and delivered 50 ms later.
  for (size_t i = 1; i < r.gps.size(); ++i) {
    EXPECT_EQ((r.gps[i].t - r.gps[i - 1].t).ns(), 100'000'000);
  }
  EXPECT_EQ(r.gps.front().fix, aerie::msgs::GpsFixType::kFix3d);
  EXPECT_NEAR(r.gps.front().lat_deg, 34.2013, 1e-4);
  // RPM by zero crossings is quantised to 60 / (2 pole pairs window).
  const double quantum = 60.0 / (2 * 7 * 0.1);
  for (const auto& s : r.rpm) {
    EXPECT_NEAR(std::remainder(s.rpm[1], quantum), 0.0, 1e-6);
  }
}

TEST(Simulator, EveryFaultHookChangesWhatItShould) {
  const std::vector<std::string> base{"seed=5"};
  const auto nominal = record(base);
  auto with = [&](const std::string& fault) {
    auto o = base;
    o.push_back("faults=[" + fault + "]");
    return record(o);
  };
  // GPS outage: no fix during [2, 3) s.
  const auto outage = with("{type: gps_outage, at_s: 2, duration_s: 1}");
  int no_fix = 0;
  for (const auto& f : outage.gps) no_fix += f.fix == aerie::msgs::GpsFixType::kNone;
  EXPECT_EQ(no_fix, 10);
  // GPS glitch: the reported position jumps by the offset.
  const auto glitch = with("{type: gps_glitch, at_s: 2, duration_s: 1, offset_m: [0, 0, 5]}");
  EXPECT_NEAR(glitch.gps[25].alt_m - nominal.gps[25].alt_m, 5.0, 1e-6);
  EXPECT_NEAR(glitch.gps[35].alt_m - nominal.gps[35].alt_m, 0.0, 1e-6);
  // Dropout: no samples from that sensor for its duration.
  const auto drop = with("{type: sensor_dropout, at_s: 2, duration_s: 1, sensor: baro}");
  EXPECT_EQ(nominal.baro.size() - drop.baro.size(), 50u);
  // Stuck: the same values repeat.
  const auto stuck = with("{type: sensor_stuck, at_s: 2, duration_s: 1, sensor: imu}");
  size_t repeats = 0;
  for (size_t i = 1; i < stuck.imu.size(); ++i) repeats += stuck.imu[i].w_B == stuck.imu[i - 1].w_B;
  EXPECT_EQ(repeats, 200u);
  // Magnetometer disturbance adds a field.
  const auto mag = with("{type: mag_disturbance, at_s: 2, duration_s: 1, field_ut: [0, 0, 40]}");
  EXPECT_GT((mag.mag[120].m_B_uT - nominal.mag[120].m_B_uT).norm(), 30.0);
  // Motor degradation: rotor 2 turns slower for the same command.
  auto spin = base;
  spin.push_back("faults=[{type: motor_degradation, at_s: 0, motor: 2, efficiency: 0.8}]");
  const auto motor = record(spin, true);
  EXPECT_NEAR(motor.rpm[30].rpm[2] / motor.rpm[30].rpm[0], 0.8, 0.03);
  EXPECT_NEAR(motor.rpm[30].rpm[0], 150.0 * 60.0 / (2.0 * M_PI), 45.0);
  // Battery capacity loss: charge vanishes at once.
  const auto battery = with("{type: battery_capacity_loss, at_s: 2, fraction: 0.4}");
  EXPECT_NEAR(nominal.soc * 6.2 - battery.soc * 3.72, 0.4 * 6.2, 0.05);
  // Wind gust pushes the vehicle.
  const auto gust = with("{type: wind_gust, at_s: 1.5, duration_s: 3, velocity_mps: [10, 0, 0]}");
  EXPECT_GT(gust.final_state.p_WB.x() - nominal.final_state.p_WB.x(), 0.3);
  // IMU bias jump: every sample in the window offset by the jump.
  const auto jump = with(
      "{type: imu_bias_jump, at_s: 2, duration_s: 1, accel_mps2: [0, 0, 0.8], "
      "gyro_radps: [0.02, 0, 0]}");
  EXPECT_NEAR(jump.imu[500].f_B.z() - nominal.imu[500].f_B.z(), 0.8, 1e-9);
  EXPECT_NEAR(jump.imu[500].w_B.x() - nominal.imu[500].w_B.x(), 0.02, 1e-9);
  EXPECT_NEAR(jump.imu[700].f_B.z() - nominal.imu[700].f_B.z(), 0.0, 1e-9);
  // Vibration: extra noise of the given rms in the window only.
  const auto shake = with(
      "{type: imu_vibration, at_s: 2, duration_s: 1, accel_rms_mps2: 2.0, gyro_rms_radps: 0.1}");
  double ss = 0.0;
  for (int i = 401; i < 600; ++i) ss += (shake.imu[i].f_B - nominal.imu[i].f_B).squaredNorm();
  EXPECT_NEAR(std::sqrt(ss / (3 * 199)), 2.0, 0.2);
  EXPECT_EQ(shake.imu[700].f_B, nominal.imu[700].f_B);
  // Baro drift: the altitude drifts at the rate from the fault's start.
  const auto drift = with("{type: baro_drift, at_s: 2, duration_s: 4, rate_mps: 1.0}");
  const auto baro_alt = [](const aerie::msgs::BaroSample& b) {
    return aerie::sim::isa_altitude_m(b.pressure_pa);
  };
  EXPECT_NEAR(baro_alt(drift.baro[250]) - baro_alt(nominal.baro[250]), 3.0, 0.05);
  // Multipath: horizontal jumps of jump_m, some of the time only.
  const auto mp = with(
      "{type: gps_multipath, at_s: 0, duration_s: 6, jump_m: 6, interval_s: 1, length_s: 0.5}");
  int jumped = 0;
  for (size_t i = 0; i < mp.gps.size(); ++i) {
    const double d = std::hypot(mp.gps[i].lat_deg - nominal.gps[i].lat_deg,
                                mp.gps[i].lon_deg - nominal.gps[i].lon_deg);
    jumped += d > 1e-5;  // about a metre
  }
  EXPECT_GT(jumped, 3);
  EXPECT_LT(jumped, static_cast<int>(mp.gps.size()) - 3);
  // Thrust loss: the same speeds, less lift.
  const auto chipped = with("{type: motor_thrust_loss, at_s: 0, motor: 1, fraction: 0.5}");
  EXPECT_LT(chipped.max_height, nominal.max_height - 0.1);
}

// A flat pack stops the motors: nothing flies on no charge.
TEST(Simulator, AFlatPackStopsTheMotors) {
  const auto flat = record({"seed=5", "initial_soc=0"});
  EXPECT_LT(flat.max_height, 0.15);
  const auto full = record({"seed=5"});
  EXPECT_GT(full.max_height, 0.5);
}

TEST(Simulator, NavigationSensorsCanBeSwitchedOff) {
  Scheduler sched;
  Simulator sim(st::default_vehicle(), st::default_scenario(), sched);
  sim.set_navigation_sensors(false);
  sched.run_until(Timestamp::from_seconds(10.0));
  EXPECT_TRUE(sim.take_imu(sched.now()).empty());
  EXPECT_TRUE(sim.take_gps(sched.now()).empty());
  EXPECT_FALSE(sim.take_battery(sched.now()).empty());
  sim.set_navigation_sensors(true);
  sched.run_until(Timestamp::from_seconds(11.0));
  EXPECT_EQ(sim.take_imu(sched.now()).size(), 201u);
}

}  // namespace

namespace {

TEST(Simulator, ChargerStopsAtFullAndStaysOff) {
  Scheduler sched;
  Simulator sim(st::default_vehicle(), st::default_scenario({"initial_soc=0.9"}), sched);
  sched.run_until(Timestamp::from_seconds(3 * 3600.0));
  EXPECT_EQ(sim.charger_state(), aerie::msgs::ChargerState::kFull);
  const double soc = sim.battery().state_of_charge();
  EXPECT_GT(soc, 0.97);
  sched.run_until(Timestamp::from_seconds(5 * 3600.0));
  EXPECT_EQ(sim.charger_state(), aerie::msgs::ChargerState::kFull);
  EXPECT_DOUBLE_EQ(sim.battery().state_of_charge(), soc);
  const auto status = sim.take_charger(sched.now());
  EXPECT_EQ(status.back().current_a, 0.0);
}

TEST(Simulator, OffThePadTheAvionicsDrainTheBattery) {
  Drop d(0.6, 0.0, 0.1);
  d.run(3.0);
  ASSERT_TRUE(d.sim->resting());
  EXPECT_FALSE(d.sim->charging_contact());
  const double soc = d.sim->battery().state_of_charge();
  d.run(3600.0);
  // 15 W for an hour from a 68.8 Wh pack is about 22 %.
  EXPECT_NEAR(soc - d.sim->battery().state_of_charge(), 15.0 / (6.2 * 11.3), 0.04);
}

TEST(Simulator, DustyPadFailsContactWithItsProbability) {
  int contacts = 0;
  const int trials = 200;
  for (int i = 0; i < trials; ++i) {
    Scheduler sched;
    Simulator sim(st::default_vehicle(),
                  st::default_scenario({"seed=" + std::to_string(i), "pad.dust_probability=0.3"}),
                  sched);
    contacts += sim.charging_contact();
  }
  EXPECT_NEAR(static_cast<double>(contacts) / trials, 0.7, 0.08);
}

}  // namespace

namespace {

TEST(Simulator, CameraFramesAtItsRateAfterItsLatencyOnlyWhenOn) {
  Scheduler sched;
  auto sc = st::default_scenario(
      {"faults=[{type: sensor_dropout, at_s: 3, duration_s: 1, sensor: camera}]"});
  Simulator sim(st::default_vehicle(), sc, sched);
  const auto cam = aerie::vision::load_camera_file(st::config("cameras/downward.yaml")).value();
  const auto bundle = aerie::vision::load_bundle_file(st::config("bundles/flight.yaml")).value();
  sim.attach_camera(cam, bundle);
  sched.run_until(Timestamp::from_seconds(1.0));
  EXPECT_TRUE(sim.take_camera(sched.now()).empty());  // off by default
  sim.set_camera(true);
  sched.run_until(Timestamp::from_seconds(2.0));
  const auto frames = sim.take_camera(sched.now());
  EXPECT_NEAR(static_cast<double>(frames.size()), cam.rate_hz, 1.0);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames[0].image.width_px, 752);
  EXPECT_LE(frames.back().t + Duration::seconds(cam.latency_s), sched.now());
  // On the pad, straight down at the charging surface: bright station, dark ground.
  EXPECT_GT(cv::mean(aerie::vision::view_of(frames.back().image))[0], 20.0);
  sched.run_until(Timestamp::from_seconds(5.0));
  int in_dropout = 0;
  for (const auto& f : sim.take_camera(sched.now()))
    in_dropout += f.t.seconds() >= 3.0 && f.t.seconds() < 4.0;
  EXPECT_EQ(in_dropout, 0);
}

}  // namespace
