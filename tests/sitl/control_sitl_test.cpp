// Closed-loop tests of the control cascade flying in the simulator (paper §6).

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/control/attitude_controller.hpp"
#include "aerie/control/mixer.hpp"
#include "aerie/control/rate_controller.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/transfer.hpp"
#include "aerie/runtime/fly.hpp"
#include "aerie/runtime/truth_state_source.hpp"
#include "aerie/sim/simulator.hpp"
#include "sitl_support.hpp"

namespace {

using aerie::Duration;
using aerie::Scheduler;
using aerie::Timestamp;
using Eigen::Vector3d;
namespace t = aerie::testing;

// A vehicle hovering at 20 m in still air, truth state, and a hand-driven
// inner cascade: the tests below feed the loops their references directly.
struct Bench {
  aerie::runtime::VehicleConfig v = t::vehicle();
  Scheduler sched;
  aerie::sim::Simulator sim{v.sim, t::scenario(), sched};
  aerie::control::AttitudeController attitude{v.control};
  aerie::control::RateController rate{v.control};
  aerie::control::Mixer mixer{v.control};
  Bench() {
    auto& s = const_cast<aerie::sim::BodyState&>(sim.state());
    aerie::msgs::MotorCommand hover;
    const double w = v.sim.model.hover_speed_radps(aerie::geometry::kGravity);
    hover.rotor_speed_radps = {w, w, w, w};
    sim.command(hover);
    s.p_WB = Vector3d(0, 0, 20);
    s.rotor_speed_radps = hover.rotor_speed_radps;
  }
  // Runs the body-rate loop (500 Hz) on `w_ref(t)` with hover thrust.
  void run_rate_loop(double seconds, const std::function<Vector3d(double)>& w_ref,
                     const std::function<void(double)>& record) {
    const double hover = aerie::geometry::kGravity * v.control.plant.mass_kg;
    const Timestamp t0 = sched.now();
    sched.add(
        "rate", Duration::period_of(v.control.body_rate_rate_hz),
        [&, t0](Timestamp tt) {
          const double s = (tt - t0).seconds();
          const auto m = mixer.mix(hover, rate.update(w_ref(s), sim.state().w_WB_B));
          aerie::msgs::MotorCommand c;
          c.rotor_speed_radps = m.rotor_speed_radps;
          sim.command(c);
          record(s);
        },
        t0);
    sched.run_until(t0 + Duration::seconds(seconds));
  }
};

TEST(ControlSitl, BodyRateLoopBandwidthFromItsStepResponse) {
  Bench b;
  std::vector<double> y;
  const double dt = 1.0 / b.v.control.body_rate_rate_hz;
  b.run_rate_loop(
      0.4, [](double) { return Vector3d(0.5, 0, 0); },
      [&](double) { y.push_back(b.sim.state().w_WB_B.x()); });
  const double bw = t::bandwidth_from_step(y, dt, 400.0);
  RecordProperty("body_rate_bandwidth_radps", std::to_string(bw));
  std::printf("measured body-rate bandwidth %.1f rad/s (configured %.0f)\n", bw,
              b.v.control.body_rate_bandwidth_radps);
  EXPECT_GT(bw, 30.0);
  EXPECT_LT(bw, 50.0);
}

TEST(ControlSitl, AttitudeLoopBandwidthFromItsStepResponse) {
  Bench b;
  std::vector<double> y;
  const double step = aerie::geometry::deg_to_rad(5.0);
  aerie::msgs::AttitudeSetpoint sp;
  const double g = aerie::geometry::kGravity;
  sp.thrust_W = Vector3d(0, -g * std::tan(step), g);  // body z tilted: a roll of +5 deg
  Vector3d w_ref = Vector3d::Zero();
  const double dt = 1.0 / b.v.control.body_rate_rate_hz;
  int k = 0;
  const int every =
      static_cast<int>(b.v.control.body_rate_rate_hz / b.v.control.attitude_rate_hz + 0.5);
  b.run_rate_loop(
      2.0,
      [&](double) {
        if (k++ % every == 0) w_ref = b.attitude.update(sp, b.sim.state().q_WB).w_B;
        return w_ref;
      },
      [&](double) { y.push_back(aerie::geometry::rpy_of(b.sim.state().q_WB).x()); });
  // After ~1.4 s the vehicle, now accelerating sideways, meets a restoring
  // moment from rotor drag at the hubs (above the centre of mass): the step
  // response proper is the first 1.4 s, where it has settled.
  y.resize(static_cast<size_t>(1.4 / dt));
  EXPECT_NEAR(y.back(), step, 0.06 * step);  // no integral action in this loop
  const double bw = t::bandwidth_from_step(y, dt, 100.0);
  std::printf("measured attitude bandwidth %.2f rad/s (configured %.1f)\n", bw,
              b.v.control.attitude_bandwidth_radps);
  EXPECT_GT(bw, 5.0);
  EXPECT_LT(bw, 10.0);
}

TEST(ControlSitl, TranslationLoopBandwidthFromItsStepResponse) {
  // The whole cascade with a 1 m step of the position reference (no
  // feed-forward: the reference jumps and the prefilter shapes the response).
  auto v = t::vehicle();
  Scheduler sched;
  aerie::sim::Simulator sim(v.sim, t::scenario(), sched);
  aerie::runtime::TruthStateSource truth(sim);
  aerie::runtime::FlightStack stack(v.control, sim, sched, truth);
  // Climb to 10 m first, then step the reference.
  auto line = aerie::guidance::build_straight_line(
      sim.state().p_WB, sim.state().p_WB + Vector3d(0, 0, 10.0), 1.0, 0.0, v.limits, v.planner);
  ASSERT_TRUE(line.ok());
  stack.arm(sched.now());
  stack.sequencer().append(std::make_shared<aerie::guidance::Trajectory>(std::move(line).value()),
                           aerie::guidance::ElementType::kSingle);
  sched.run_until(Timestamp::from_seconds(25.0));
  ASSERT_NEAR(sim.state().p_WB.z(), 10.118, 0.05);
  const Vector3d start = sim.state().p_WB;
  aerie::msgs::TrajectoryPoint target;
  target.p_WB = start + Vector3d(1.0, 0, 0);
  stack.sequencer().clear();
  stack.sequencer().append(std::make_shared<aerie::guidance::Trajectory>(
                               aerie::guidance::make_transfer(target, target, 60.0)),
                           aerie::guidance::ElementType::kSingle);
  std::vector<double> y;
  const double dt = 0.01;
  sched.add(
      "record", Duration::seconds(dt),
      [&](Timestamp) { y.push_back(sim.state().p_WB.x() - start.x()); }, sched.now());
  sched.run_until(sched.now() + Duration::seconds(20.0));
  EXPECT_NEAR(y.back(), 1.0, 0.02);
  double overshoot = 0.0;
  for (double x : y) overshoot = std::max(overshoot, x - 1.0);
  const double bw = t::bandwidth_from_step(y, dt, 20.0);
  std::printf("measured translation bandwidth %.2f rad/s (configured %.1f), overshoot %.1f %%\n",
              bw, v.control.translation_bandwidth_radps, 100.0 * overshoot);
  EXPECT_GT(bw, 1.0);
  EXPECT_LT(bw, 2.0);
  EXPECT_LT(overshoot, 0.05);
}

TEST(ControlSitl, TwoMinuteMissionInStillAir) {
  aerie::runtime::FlyOptions truth;
  truth.state = aerie::runtime::StateSourceKind::kTruth;  // control alone, as the paper's SITL
  auto r =
      aerie::runtime::fly(t::vehicle(), t::scenario(), t::mission("survey-2min"), truth).value();
  std::printf("still air: rms %.4f m, max %.4f m, tilt %.2f deg, %.0f s\n", r.tracking_rms_m,
              r.tracking_max_m, r.max_tilt_deg, r.sim_s);
  EXPECT_TRUE(r.landed) << r.failure;
  EXPECT_FALSE(r.crashed);
  EXPECT_GT(r.sim_s, 120.0);
  EXPECT_LT(r.tracking_rms_m, 0.05);
  EXPECT_LT(r.tracking_max_m, 0.15);
  EXPECT_LT(r.touchdown_error_m, 0.05);
}

TEST(ControlSitl, TwoMinuteMissionIn30KmhTurbulentWind) {
  const auto v = t::vehicle();
  for (int seed : {1, 2, 3}) {
    aerie::runtime::FlyOptions o;
    o.record_trace = true;
    o.state = aerie::runtime::StateSourceKind::kTruth;  // control alone, as the paper's SITL
    auto r =
        aerie::runtime::fly(
            v,
            t::scenario({"seed=" + std::to_string(seed), "wind.mean_kmh=30", "wind.turbulence=1"}),
            t::mission("survey-2min"), o)
            .value();
    std::printf("30 km/h, seed %d: rms %.3f m, max %.3f m, tilt %.2f deg\n", seed, r.tracking_rms_m,
                r.tracking_max_m, r.max_tilt_deg);
    EXPECT_TRUE(r.landed) << r.failure;
    EXPECT_FALSE(r.crashed) << r.crash_reason;
    EXPECT_LT(r.tracking_rms_m, 0.20);
    // The tilt never leaves the 20-degree cone.
    double max_tilt = 0.0;
    for (const auto& s : r.trace) max_tilt = std::max(max_tilt, s.tilt_rad);
    EXPECT_LE(max_tilt, v.control.tilt_max_rad);
    EXPECT_GT(max_tilt, 0.5 * v.control.tilt_max_rad);  // the wind made it work
  }
}

TEST(ControlSitl, SameSeedSameFlightBitForBit) {
  aerie::runtime::FlyOptions o;
  o.record_trace = true;  // with the EKF: the whole stack must be deterministic
  const auto sc = t::scenario({"seed=4", "wind.mean_kmh=20", "wind.turbulence=1"});
  const auto a = aerie::runtime::fly(t::vehicle(), sc, t::mission("field-survey"), o).value();
  const auto b = aerie::runtime::fly(t::vehicle(), sc, t::mission("field-survey"), o).value();
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) {
    ASSERT_EQ(a.trace[i].p_true, b.trace[i].p_true) << i;
    ASSERT_EQ(a.trace[i].v_true, b.trace[i].v_true) << i;
  }
  EXPECT_EQ(a.tracking_rms_m, b.tracking_rms_m);
  EXPECT_EQ(a.touchdown_error_m, b.touchdown_error_m);
}

}  // namespace

namespace {

TEST(ControlSitl, EmergencyLandingControllerDescendsAt2MpsAndTouchesDownSafely) {
  // The state estimate is lost while hovering on the first waypoint at 10 m.
  aerie::runtime::FlyOptions o;
  o.record_trace = true;
  o.state = aerie::runtime::StateSourceKind::kTruth;
  o.state_lost_at_s = 17.0;
  auto r = aerie::runtime::fly(t::vehicle(), t::scenario(), t::mission("field-survey"), o).value();
  EXPECT_FALSE(r.crashed) << r.crash_reason;
  EXPECT_TRUE(r.landed) << r.failure;
  double z_at_loss = 0.0, v_min = 1e9, v_max = -1e9, v_sum = 0.0;
  int n = 0;
  for (const auto& s : r.trace) {
    if (s.t_s <= 17.0) z_at_loss = s.p_true.z();
    // The steady descent: after the drop phase (2 / (0.25 g) = 0.8 s) and
    // above the last half metre.
    if (s.phase == aerie::runtime::FlightPhase::kEmergency && s.t_s > 17.0 + 1.5 &&
        s.p_true.z() > 0.6) {
      v_min = std::min(v_min, -s.v_true.z());
      v_max = std::max(v_max, -s.v_true.z());
      v_sum += -s.v_true.z();
      ++n;
    }
  }
  ASSERT_GT(n, 100);
  std::printf("emergency descent from %.1f m: %.3f m/s mean, %.3f..%.3f m/s\n", z_at_loss,
              v_sum / n, v_min, v_max);
  EXPECT_GT(z_at_loss, 9.5);
  EXPECT_GE(v_min, 1.8);
  EXPECT_LE(v_max, 2.2);
}

}  // namespace
