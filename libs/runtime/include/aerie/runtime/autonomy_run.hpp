#pragma once
/// The whole system in SITL (`aerie sim`): the simulator with the camera,
/// the estimator, the flight stack, the landing vision and the autonomy
/// engine, for a scenario's duration, scored against the simulator's truth.
/// Nothing in the loop reads the truth; only the scoring does.

#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/autonomy/engine.hpp"
#include "aerie/core/result.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/runtime/run_observer.hpp"
#include "aerie/runtime/run_scoring.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::runtime {

/// Where a run stood at a moment the vehicle was at rest on the ground, with
/// the engine's storage snapshotted beside it: what `aerie sim --resume`
/// continues from (docs/reliability.md, "Resuming a run").
struct RunCheckpoint {
  Timestamp t;
  double soc = 1.0;  ///< the pack's true state of charge
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  double wind_direction_rad = 0.0;
  int last_flight = 0;  ///< the last flight scored (and written out)
  RunTally tally;       ///< the run's counts so far
  std::vector<Eigen::Vector2d> touchdowns_P;
  std::map<std::string, double> time_in_state_s;
  int charge_failures = 0, aborted_approaches = 0;
};

/// The pack and the master state at one moment of a run (battery.csv).
struct RunSample {
  double t_s = 0.0;
  double soc = 0.0;        ///< the pack's state of charge (truth), 0-1
  double voltage_v = 0.0;  ///< its terminal voltage (truth)
  std::string_view state;  ///< the master state's name
};

struct AutonomyRunOptions {
  double duration_s = 3600.0;
  /// The engine's permanent storage (empty: a fresh file is not kept).
  std::string storage_path;
  /// The onboard capture store's directory, for a vehicle with a payload
  /// (empty: a fresh one is not kept). Its index is in the storage.
  std::string payload_dir;
  /// The landing station the vehicle checks in with and downlinks to while
  /// it rests on the pad (empty: none), and the vehicle's bearer token.
  std::string station_url, station_token;
  /// The station's operator token, with which the scenario's `operator:`
  /// timeline is carried out (needed when the scenario has one).
  std::string station_operator_token;
  /// A flight still in the air at the end of the duration is flown to its
  /// end, for at most this long [s].
  double finish_flight_s = 900.0;
  /// Stop after this many flights have ended (0: run for the duration).
  int max_flights = 0;
  /// Called about once per simulated minute with the time [s] (progress).
  std::function<void(double sim_s, int flights)> progress;
  /// Called every `sample_period_s` of simulated time (at the first engine
  /// tick at or after each multiple of it).
  std::function<void(const RunSample&)> on_sample;
  double sample_period_s = 10.0;
  /// Called with each event as an engine logs it.
  std::function<void(const autonomy::EventRecord&)> on_event;
  /// Called with each flight once it has ended (at its touchdown; a flight
  /// still in the air at the end of the run, at the end), in order.
  std::function<void(const ScoredFlight&)> on_flight;
  /// Shown the run as it goes (a recording, a live view); none: nothing.
  /// It must outlive the run.
  RunObserver* observer = nullptr;
  /// Keep every event in the report (a long run that streams them out need not).
  bool keep_events = true;
  /// Polled at every engine tick: true ends the run there (a signal).
  std::function<bool()> stop_requested;
  /// Continue the run from this checkpoint (the storage at `storage_path`
  /// must be the checkpoint's snapshot).
  std::optional<RunCheckpoint> resume;
  /// Keep the latest checkpoint here (empty: none): a snapshot of the storage
  /// holding `checkpoint_note` of the checkpoint, taken at every flight's end
  /// once the vehicle is at rest and every `checkpoint_interval_s` on the
  /// ground.
  std::string checkpoint_path;
  double checkpoint_interval_s = 600.0;
  std::function<std::string(const RunCheckpoint&)> checkpoint_note;
};

struct AutonomyRunReport {
  double sim_s = 0.0, wall_s = 0.0;
  std::vector<ScoredFlight> flights;  ///< those ended in this run (after a resume's checkpoint)
  int flights_before = 0;             ///< flights ended before a resume's checkpoint
  [[nodiscard]] int total_flights() const {
    return flights_before + static_cast<int>(flights.size());
  }
  std::vector<autonomy::EventRecord> events;
  std::map<std::string, double> time_in_state_s;
  int landed_on_pad = 0, landed_off_pad = 0, emergency_landings = 0, crashes = 0;
  int searches = 0, aborted_approaches = 0, charge_failures = 0;
  /// None below runtime::kMinTouchdownsFor2Sigma touchdowns.
  std::optional<double> landing_error_2sigma_major_m, landing_error_2sigma_minor_m;
  double data_flight_fraction = 0.0;
  std::string final_state;
  std::optional<std::string> crash_reason;
  std::optional<std::string> storage_error;
  std::optional<std::string> grounded_reason;  ///< why, when the run ends grounded
  int engine_flight_count = 0;
  bool interrupted = false;  ///< ended by stop_requested before its time
  /// The last checkpoint that could not be written (the run went on).
  std::optional<std::string> checkpoint_error;
  /// The onboard store over the whole deployment (a resumed run's included):
  /// captures stored, their bytes, and captures refused for a full store.
  int64_t captures = 0, capture_bytes = 0, captures_refused = 0;
  /// Downlinked and acknowledged by the station, the simulated seconds spent
  /// sending, and captures lost (never acknowledged, their file gone).
  int64_t downlinked = 0, downlinked_bytes = 0, data_lost = 0;
  double downlink_s = 0.0;
  /// Transfers cut in the middle by a lost link or station (each resumed).
  int64_t link_interruptions = 0;
  /// The last refusal the station answered with, if any.
  std::optional<std::string> link_error;
  /// Why the payload stopped recording (the store failed), if it did.
  std::optional<std::string> payload_error;
  /// The pack's charge at the end, and whether the vehicle rests on the pad
  /// (the operator's end command leaves it there, charged).
  double final_soc = 0.0;
  bool on_pad = false;
};

[[nodiscard]] Result<AutonomyRunReport> run_autonomy(const VehicleConfig& vehicle,
                                                     const sim::Scenario& scenario,
                                                     const guidance::MissionSpec& mission,
                                                     const AutonomyRunOptions& options);

}  // namespace aerie::runtime
