// Simulator benchmarks (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/sim/simulator.hpp"

namespace {

using aerie::Duration;
using aerie::Scheduler;
using aerie::Timestamp;

aerie::sim::SimVehicle vehicle() {
  return aerie::sim::SimVehicle::read(
      aerie::params::Reader::from_file(AERIE_SOURCE_DIR "/config/vehicles/pelican.yaml"));
}

aerie::sim::Scenario scenario(std::vector<std::string> overrides = {}) {
  return aerie::sim::load_scenario(AERIE_SOURCE_DIR "/config/scenarios/default.yaml", overrides)
      .value();
}

// One RK4 step of the rigid body, rotors, drag and contacts.
void BM_PhysicsStep(benchmark::State& state) {
  const auto v = vehicle();
  const aerie::sim::Dynamics d(v.model, aerie::geometry::kGravity);
  aerie::sim::BodyState s;
  s.p_WB = Eigen::Vector3d(0, 0, 10);
  aerie::sim::DynamicsInput in;
  const double w = v.model.hover_speed_radps(aerie::geometry::kGravity);
  for (int i = 0; i < 4; ++i) s.rotor_speed_radps[i] = in.rotor_target_radps[i] = w;
  in.wind_W = Eigen::Vector3d(5, 1, 0);
  for (auto _ : state) {
    d.step(s, in, 1e-3);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_PhysicsStep);

// One simulated second of flight: 1 kHz physics with every sensor at its rate.
// Real-time factor = 1 s / time per iteration.
void BM_FlightSecond(benchmark::State& state) {
  const auto v = vehicle();
  Scheduler sched;
  aerie::sim::Simulator sim(v, scenario({"wind.mean_kmh=10", "wind.turbulence=1"}), sched);
  aerie::msgs::MotorCommand hover;
  const double w = v.model.hover_speed_radps(aerie::geometry::kGravity) * 1.0005;
  hover.rotor_speed_radps = {w, w, w, w};
  sim.command(hover);
  size_t samples = 0;
  for (auto _ : state) {
    sched.run_until(sched.now() + Duration::seconds(1.0));
    samples += sim.take_imu(sched.now()).size() + sim.take_gps(sched.now()).size() +
               sim.take_baro(sched.now()).size() + sim.take_mag(sched.now()).size();
    // Keep the open-loop vehicle in the air for as long as the benchmark runs.
    auto& s = const_cast<aerie::sim::BodyState&>(sim.state());
    s.p_WB = Eigen::Vector3d(0, 0, 20);
    s.v_WB.setZero();
    s.w_WB_B.setZero();
    s.q_WB.setIdentity();
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_FlightSecond)->Unit(benchmark::kMicrosecond);

// Ten hours resting on the charger, navigation sensors off as the stack does.
void BM_TenHoursOnCharger(benchmark::State& state) {
  const auto v = vehicle();
  for (auto _ : state) {
    Scheduler sched;
    aerie::sim::Simulator sim(v, scenario({"initial_soc=0.2"}), sched);
    sim.set_navigation_sensors(false);
    sched.run_until(Timestamp::from_seconds(10 * 3600.0));
    benchmark::DoNotOptimize(sim.battery().state_of_charge());
    (void)sim.take_battery(sched.now());
    (void)sim.take_charger(sched.now());
  }
}
BENCHMARK(BM_TenHoursOnCharger)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
