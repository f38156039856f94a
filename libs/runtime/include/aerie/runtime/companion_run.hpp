#pragma once
/// `aerie vehicle`: the onboard software on a companion computer beside a
/// MAVLink autopilot (docs/companion.md). The autopilot keeps its estimator
/// and its position controller; aerie's autonomy engine, guidance, landing
/// vision and storage run here and fly it by streaming setpoints under
/// PX4's offboard rules (runtime::OffboardControl).
///
/// The run's loop, on the wall clock:
///   - read what the autopilot sent (runtime::CompanionVehicle and
///     AutopilotStateSource see it through companion::TelemetryReader);
///   - run the onboard scheduler up to the autopilot's clock (its latest
///     time_boot_ms): the companion's time is the vehicle's own;
///   - the station link, while the vehicle rests on the pad (a check-in,
///     each flight's report, the campaign's gate and mission updates);
///   - send the setpoints and commands due, a LANDING_TARGET for each frame
///     in which the vision saw the pad (PX4's precision landing can use
///     it), and a heartbeat at `heartbeat_hz`.
/// No autopilot heard within `connect_timeout_s`, or silent for
/// `link_timeout_s` later, ends the run with an error.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autonomy/engine.hpp"
#include "aerie/core/result.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/mavlink/transport.hpp"
#include "aerie/runtime/camera_source.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::runtime {

struct CompanionRunOptions {
  mavlink::LinkAddress autopilot;  ///< where the autopilot is (udp://, udpin://, serial)
  /// How long to fly, on the autopilot's clock, from the first heartbeat.
  double duration_s = 3600.0;
  double finish_flight_s = 900.0;
  int max_flights = 0;       ///< stop after this many flights (0: the duration)
  std::string storage_path;  ///< the engine's storage (empty: a fresh temporary file)
  /// The landing station the vehicle checks in with while it rests on the
  /// pad (empty: none), and the vehicle's bearer token.
  std::string station_url, station_token;
  std::function<void(const autonomy::EventRecord&)> on_event;
  /// Called every hour flown on the autopilot's clock, with that time and
  /// the wall's [s] and the flights so far (resources.csv's rows).
  std::function<void(double flown_s, double wall_s, int flights)> hourly;
  /// Called with each flight once it has touched down (the engine's view).
  std::function<void(const autonomy::FlightRecord&)> on_flight;
  /// What the autopilot says (STATUSTEXT), at the companion's time (the
  /// autopilot's clock, as the engine's events are) [s].
  std::function<void(double t_s, const std::string&)> on_autopilot_text;
  /// What the companion itself has to say of the link (telemetry rates the
  /// autopilot did not take), at the companion's time [s].
  std::function<void(double t_s, const std::string&)> on_note;
  /// Polled in the loop: true ends the run there (a signal).
  std::function<bool()> stop_requested;
};

struct CompanionRunReport {
  double flown_s = 0.0, wall_s = 0.0;  ///< on the autopilot's clock, and the wall's
  std::vector<autonomy::FlightRecord> flights;
  std::vector<autonomy::EventRecord> events;  ///< the engine's and the station link's
  std::string final_state;
  std::optional<std::string> grounded_reason;
  /// What the autopilot said, in order (STATUSTEXT).
  std::vector<std::string> autopilot_texts;
  /// The telemetry rates the autopilot did not take (StreamRequests::refusals).
  std::string rates_refused;
  uint64_t setpoints_sent = 0, commands_sent = 0, heartbeats_heard = 0, camera_frames = 0;
  uint64_t landing_targets_sent = 0;  ///< LANDING_TARGET, one per frame that saw the pad
  /// Why the camera last dropped its stream or gave up ("" if it did not).
  std::string camera_error;
  bool interrupted = false;
};

/// What a companion run flies, checked before anything is opened: the
/// vehicle (its file's `companion` section names an autopilot this program
/// flies), the mission planned within its limits, and the tag bundle.
struct CompanionSetup {
  const VehicleConfig* vehicle = nullptr;
  const sim::Scenario* site = nullptr;
  const guidance::MissionSpec* mission = nullptr;
  guidance::Trajectory planned;
  vision::TagBundle bundle;
};
/// The setup, or the one sentence that says what is wrong with the input.
/// The three inputs outlive the setup.
[[nodiscard]] Result<CompanionSetup> prepare_companion(const VehicleConfig& vehicle,
                                                       const sim::Scenario& site,
                                                       const guidance::MissionSpec& mission);

/// Flies the setup with its navigation camera `camera`
/// (runtime::open_camera_source); an error is the run's (no autopilot, the
/// autopilot lost, the storage).
[[nodiscard]] Result<CompanionRunReport> run_companion(CompanionSetup setup,
                                                       std::unique_ptr<CameraSource> camera,
                                                       const CompanionRunOptions& options);

}  // namespace aerie::runtime
