#include "aerie/runtime/fly.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/ekf_state_source.hpp"
#include "aerie/runtime/sitl_site.hpp"
#include "aerie/runtime/truth_state_source.hpp"
#include "run_view.hpp"

namespace aerie::runtime {

Result<FlightReport> fly(const VehicleConfig& vehicle, const sim::Scenario& scenario,
                         const guidance::MissionSpec& mission, const FlyOptions& options) {
  auto planned = guidance::build_mission_trajectory(mission, vehicle.limits, vehicle.planner);
  if (!planned) {
    // A mission read from a file is named by the message with its line.
    return mission.source.empty()
               ? Error{"mission " + mission.name + ": " + planned.error().message}
               : planned.error();
  }

  const auto wall_start = std::chrono::steady_clock::now();
  Scheduler scheduler;
  sim::Simulator sim(vehicle.sim, scenario, scheduler);
  TruthStateSource truth(sim);
  EkfStateSource ekf(sim, estimator_params_for(scenario, vehicle.estimator),
                     site_of(scenario, vehicle.sim.model));
  StateSource& source = options.state == StateSourceKind::kEkf ? static_cast<StateSource&>(ekf)
                                                               : static_cast<StateSource&>(truth);
  std::optional<Timestamp> lost_at;
  if (options.state_lost_at_s) lost_at = Timestamp::from_seconds(*options.state_lost_at_s);
  LossyStateSource lossy(source, lost_at);
  FlightStack stack(vehicle.control, sim, scheduler, lossy);
  std::optional<guidance::Trajectory> track;
  if (options.observer) track = *planned;
  ScriptedFlight pilot(stack, vehicle, std::move(planned).value(), options.script);
  Timestamp last_gps;
  if (options.observer) {
    RunSetup setup;
    detail::world_setup(setup, scenario, site_of(scenario, vehicle.sim.model));
    setup.vehicle = vehicle.name;
    setup.navigation = options.state == StateSourceKind::kEkf ? "ekf" : "truth";
    setup.planned_W = detail::track_of(*track, pilot.home());
    options.observer->setup(setup);
  }
  stack.set_pilot([&](Timestamp t) { pilot.step(t); });

  FlightReport report;
  double sum_sq = 0.0, est_sq = 0.0, est_vel_sq = 0.0, gps_sq = 0.0;
  long samples = 0, gps_n = 0;
  Timestamp last_gps_t;
  const double rest_height = sim.state().p_WB.z();
  // Scoring runs after the stack's translation group, on the simulator's truth.
  scheduler.add(
      "score", Duration::period_of(vehicle.control.translation_rate_hz), [&](Timestamp t) {
        const sim::BodyState& s = sim.state();
        const double tilt = geometry::tilt_of(s.q_WB);
        report.max_tilt_deg = std::max(report.max_tilt_deg, geometry::rad_to_deg(tilt));
        const bool flying = pilot.phase() != FlightPhase::kOnPad &&
                            pilot.phase() != FlightPhase::kLanded &&
                            pilot.phase() != FlightPhase::kEmergency;
        const bool airborne = s.p_WB.z() > rest_height + 0.05;
        if (flying && airborne) {
          const msgs::TrajectoryPoint ref =
              stack.reference().extrapolated((t - stack.reference().t).seconds());
          const double e = (ref.p_WB - s.p_WB).norm();
          sum_sq += e * e;
          ++samples;
          report.tracking_max_m = std::max(report.tracking_max_m, e);
          const msgs::StateEstimate est = stack.state();
          est_sq += (est.p_WB - s.p_WB).squaredNorm();
          est_vel_sq += (est.v_WB - s.v_WB).squaredNorm();
          // The raw GPS error at the latest fix (against the true antenna position then).
          if (options.state == StateSourceKind::kEkf && ekf.last_gps()) {
            const auto& [tg, pg] = *ekf.last_gps();
            if (tg != last_gps_t) {
              last_gps_t = tg;
              const Eigen::Vector3d antenna = s.p_WB + s.q_WB * vehicle.sim.sensors.gps.antenna_B;
              gps_sq += (pg - antenna).squaredNorm();
              ++gps_n;
            }
          }
        }
        if (options.record_trace && airborne) {
          report.trace.push_back({t.seconds(), stack.reference().p_WB, s.p_WB, s.v_WB,
                                  stack.state().p_WB, tilt, pilot.phase()});
        }
        if (options.observer) {
          RunTick k;
          detail::world_tick(k, t, sim);
          const msgs::StateEstimate est = stack.state();
          k.T_WE = {est.p_WB, est.q_WB};
          k.v_WE = est.v_WB;
          k.estimate_valid = est.valid;
          if (options.state == StateSourceKind::kEkf) {
            k.variance = detail::ekf_variances(ekf);
            k.gps = detail::new_fix(ekf, last_gps);
          }
          k.setpoint = stack.reference();
          k.airborne = flying;
          k.state = to_string(pilot.phase());
          options.observer->tick(k);
        }
        if (options.observe) {
          options.observe(t, sim,
                          options.state == StateSourceKind::kEkf ? &ekf.estimator() : nullptr);
        }
        if ((pilot.done() && sim.resting()) || sim.crash()) scheduler.request_stop();
      });
  scheduler.run_until(Timestamp::from_seconds(options.timeout_s));

  report.sim_s = scheduler.now().seconds();
  report.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double n = std::max<double>(1.0, static_cast<double>(samples));
  report.tracking_rms_m = std::sqrt(sum_sq / n);
  report.estimate_rms_m = std::sqrt(est_sq / n);
  report.estimate_vel_rms_mps = std::sqrt(est_vel_sq / n);
  report.gps_rms_m = gps_n > 0 ? std::sqrt(gps_sq / static_cast<double>(gps_n)) : 0.0;
  report.crashed = sim.crash().has_value();
  if (report.crashed) report.crash_reason = sim.crash()->reason;
  report.landed = pilot.done() && sim.resting() && !report.crashed;
  report.failure = pilot.failure();
  report.position_held = pilot.position_held();
  report.mission_flown = pilot.mission_flown();
  if (!report.landed && report.failure.empty() && !report.crashed) {
    char why[128];
    if (pilot.phase() == FlightPhase::kOnPad) {
      std::snprintf(why, sizeof why,
                    "did not take off in %g s: the state estimate never became valid",
                    options.timeout_s);
    } else {
      std::snprintf(why, sizeof why, "not landed after %g s (phase %s)", options.timeout_s,
                    to_string(pilot.phase()));
    }
    report.failure = why;
  }
  report.touchdown_error_m = (sim.state().p_WB - pilot.home()).head<2>().norm();
  report.landed_home = report.landed && report.touchdown_error_m <= options.max_touchdown_error_m;
  return report;
}

}  // namespace aerie::runtime
