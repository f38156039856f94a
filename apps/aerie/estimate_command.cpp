#include "estimate_command.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerie/estimation/log_replay.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "cli_support.hpp"

namespace aerie::cli {
namespace {

struct ReplayCliOptions {
  std::string format = "inertialnav";
  std::string dir;
  std::string vehicle;
  std::string params;  ///< the replay's parameter file
  std::string track;   ///< CSV of the estimate (and the reference) per IMU step
  bool json = false;
  bool ignore_delays = false;
  double declination_deg = 0.0, inclination_deg = 0.0;
};

// One row per IMU step: ours (attitude as a unit quaternion, body FLU to
// ENU), then the onboard reference (empty cells where
// the log has no reference sample close in time). ENU, metres, m/s.
std::string track_csv(const estimation::ReplayReport& r) {
  std::ostringstream csv;
  csv << "t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,ref_px,ref_py,ref_pz,ref_vx,ref_vy,ref_vz\n";
  csv.precision(9);
  for (const auto& row : r.track) {
    csv << row.t_s;
    for (int k = 0; k < 3; ++k) csv << ',' << row.p_W[k];
    for (int k = 0; k < 3; ++k) csv << ',' << row.v_W[k];
    csv << ',' << row.q_WB.w() << ',' << row.q_WB.x() << ',' << row.q_WB.y() << ',' << row.q_WB.z();
    for (const auto& ref : {row.p_ref_W, row.v_ref_W}) {
      for (int k = 0; k < 3; ++k) {
        csv << ',';
        if (ref) csv << (*ref)[k];
      }
    }
    csv << '\n';
  }
  return csv.str();
}

void print_replay(const ReplayCliOptions& o, const estimation::ReplayOptions& ro,
                  const estimation::ReplayReport& r, double wall);

void run_replay(const ReplayCliOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  auto vehicle = runtime::load_vehicle_config(
      o.vehicle.empty() ? config_path("vehicles/pelican.yaml") : o.vehicle);
  if (!vehicle) throw CommandError(vehicle.error().message);
  auto profile = estimation::ReplayProfile::load(
      o.params.empty() ? config_path("replay/inertialnav.yaml") : o.params);
  if (!profile) throw CommandError(profile.error().message);
  auto log = estimation::read_inertialnav_log(o.dir);
  if (!log) throw CommandError(log.error().message);
  // The estimator's noise model for this vehicle's own sensors does not fit a
  // different autopilot's: the replay's file gives that class of sensors'
  // (see docs/estimation.md).
  const estimation::EstimatorParams p = profile->noise.applied_to(vehicle->estimator);
  estimation::ReplayOptions ro = profile->options;
  ro.declination_deg = o.declination_deg;
  ro.inclination_deg = o.inclination_deg;
  ro.ignore_delays = o.ignore_delays;
  const estimation::ReplayReport r = estimation::replay(*log, p, ro);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A NaN never reaches a file: the track is written only when finite.
  if (!o.track.empty() && r.finite) write_file_atomically(o.track, track_csv(r));
  print_replay(o, ro, r, wall);
  if (!r.finite) {
    throw RunFailed(o.dir + ": the estimate went NaN" +
                    std::string(o.track.empty() ? "" : "; " + o.track + " was not written"));
  }
}

void print_replay(const ReplayCliOptions& o, const estimation::ReplayOptions& ro,
                  const estimation::ReplayReport& r, double wall) {
  auto or_null = [&](double v) { return r.has_reference ? nlohmann::json(v) : nlohmann::json(); };
  if (o.json) {
    nlohmann::json j = {
        {"duration_s", r.duration_s},
        {"pos_h_rms_m", or_null(r.pos_h_rms_m)},
        {"pos_v_rms_m", or_null(r.pos_v_rms_m)},
        {"vel_rms_mps", or_null(r.vel_rms_mps)},
        {"vel_h_rms_mps", or_null(r.vel_h_rms_mps)},
        {"vel_v_rms_mps", or_null(r.vel_v_rms_mps)},
        {"pos_h_rms_all_m", or_null(r.pos_h_rms_all_m)},
        {"vel_rms_all_mps", or_null(r.vel_rms_all_mps)},
        {"max_jump_m", r.max_jump_m},
        {"max_jump_before_glitch_m", r.max_jump_before_glitch_m},
        {"gps_rejected", r.gps_rejected},
        {"gps_used", r.gps_used},
        {"glitch_t_s", r.glitch_t_s ? nlohmann::json(*r.glitch_t_s) : nlohmann::json()},
        {"glitch_gps_distance_m", r.glitch_gps_distance_m},
        {"glitch_reference_gps_distance_m", r.glitch_reference_gps_distance_m},
        {"finite", r.finite},
        {"wall_s", wall}};
    if (r.rest_to_s > r.rest_from_s) {
      j["rest_from_s"] = r.rest_from_s;
      j["rest_to_s"] = r.rest_to_s;
      j["rest_vel_rms_mps"] = r.rest_vel_rms_mps;
      j["rest_vel_v_rms_mps"] = r.rest_vel_v_rms_mps;
      j["rest_ref_vel_rms_mps"] = or_null(r.rest_ref_vel_rms_mps);
      j["rest_ref_vel_v_rms_mps"] = or_null(r.rest_ref_vel_v_rms_mps);
      j["vz_change_vs_imu_rms_mps"] = r.vz_change_vs_imu_rms_mps;
      j["ref_vz_change_vs_imu_rms_mps"] = or_null(r.ref_vz_change_vs_imu_rms_mps);
    }
    if (r.hard_iron) {
      j["mag_hard_iron_ut"] = {r.hard_iron->offset.x(), r.hard_iron->offset.y(),
                               r.hard_iron->offset.z()};
      j["mag_field_ut"] = r.hard_iron->radius;
    }
    std::cout << j.dump() << std::endl;
    return;
  }
  std::printf("replayed %.1f s of %s in %.2f s (%d GPS fixes fused, %d rejected by the gate)\n",
              r.duration_s, o.dir.c_str(), wall, r.gps_used, r.gps_rejected);
  if (r.hard_iron) {
    std::printf(
        "  magnetometer hard iron fitted: [%.1f %.1f %.1f] uT, field %.1f uT (residual %.2f)\n",
        r.hard_iron->offset.x(), r.hard_iron->offset.y(), r.hard_iron->offset.z(),
        r.hard_iron->radius, r.hard_iron->rms_residual);
  }
  if (r.glitch_t_s) {
    std::printf(
        "  GPS glitch from %.1f s: the GPS went %.1f m from our estimate (%.1f m from the onboard "
        "one)\n",
        *r.glitch_t_s, r.glitch_gps_distance_m, r.glitch_reference_gps_distance_m);
  }
  if (r.has_reference) {
    std::printf(
        "  vs the onboard estimate%s: position %.3f m horizontal, %.3f m vertical RMS; velocity "
        "%.3f m/s RMS (%.3f horizontal, %.3f vertical)\n",
        r.glitch_t_s ? " before the glitch" : "", r.pos_h_rms_m, r.pos_v_rms_m, r.vel_rms_mps,
        r.vel_h_rms_mps, r.vel_v_rms_mps);
    if (r.glitch_t_s) {
      std::printf("  over the whole log: position %.3f m horizontal RMS, velocity %.3f m/s RMS\n",
                  r.pos_h_rms_all_m, r.vel_rms_all_mps);
    }
  } else if (r.log_has_reference) {
    std::printf(
        "  (the log's onboard estimate was not compared: our estimate never started, or no "
        "onboard sample fell within the replay)\n");
  } else {
    std::printf("  (the log has no onboard reference to compare with)\n");
  }
  if (r.rest_to_s > r.rest_from_s) {
    std::printf(
        "  at rest before takeoff (%.1f-%.1f s, true velocity zero): ours %.3f m/s RMS (%.3f "
        "vertical)",
        r.rest_from_s, r.rest_to_s, r.rest_vel_rms_mps, r.rest_vel_v_rms_mps);
    if (r.has_reference) {
      std::printf(", the onboard estimate %.3f m/s (%.3f vertical)", r.rest_ref_vel_rms_mps,
                  r.rest_ref_vel_v_rms_mps);
    }
    std::printf("\n");
    std::printf(
        "  vertical velocity change over %.1f s minus the IMU's integral, in flight: ours %.3f m/s "
        "RMS",
        ro.imu_consistency_window_s, r.vz_change_vs_imu_rms_mps);
    if (r.has_reference)
      std::printf(", the onboard estimate %.3f m/s", r.ref_vz_change_vs_imu_rms_mps);
    std::printf("\n");
  }
  std::printf("  largest position jump %.3f m", r.max_jump_m);
  if (r.glitch_t_s) std::printf(" (%.3f m before the glitch)", r.max_jump_before_glitch_m);
  std::printf("; %s\n", r.finite ? "no NaN" : "NaN in the estimate");
  std::fflush(stdout);
}

}  // namespace

void add_estimate_commands(CLI::App& app) {
  auto o = std::make_shared<ReplayCliOptions>();
  CLI::App* est = app.add_subcommand("estimate", "State estimation tools");
  est->require_subcommand(1);
  CLI::App* rp = est->add_subcommand("replay", "Run the EKF over a real flight log");
  rp->add_option("--format", o->format, "Log format")
      ->check(CLI::IsMember({"inertialnav"}))
      ->required();
  rp->add_option("DIR", o->dir, "Directory of an unzipped log")->required();
  rp->add_option("--vehicle", o->vehicle,
                 "Vehicle YAML, for its estimator section (default: vehicles/pelican.yaml)");
  rp->add_option("--replay-params", o->params,
                 "The replay's parameter file: the noise of the log's class of sensors and the "
                 "replay's thresholds (default: replay/inertialnav.yaml)");
  // No default: a field that fits one site is wrong for every other log.
  rp->add_option("--declination-deg", o->declination_deg,
                 "Magnetic declination at the log's site and date (e.g. from NOAA's or BGS's "
                 "field calculator; 8.5 for the f450 log)")
      ->check(CLI::Range(-180.0, 180.0))
      ->required();
  rp->add_option("--inclination-deg", o->inclination_deg,
                 "Magnetic inclination there (66 for the f450 log)")
      ->check(CLI::Range(-90.0, 90.0))
      ->required();
  rp->add_flag("--ignore-delays", o->ignore_delays,
               "Fuse samples at their log time (no latency compensation)");
  rp->add_option("--track", o->track, "Write the estimate and the reference per IMU step (CSV)");
  rp->add_flag("--json", o->json, "Print one JSON object");
  rp->callback([o] { run_replay(*o); });
}

}  // namespace aerie::cli
