#pragma once
/// The autonomy engine (paper §7): the master state machine, the four
/// autopilots, the battery policy, the charging supervisor, the health
/// monitor and permanent storage, stepped together at 20 Hz. The master
/// decides; the engine only turns what it observes into events and starts
/// (or aborts) what the new state calls for.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/autonomy/battery_policy.hpp"
#include "aerie/autonomy/emergency_lander.hpp"
#include "aerie/autonomy/health_monitor.hpp"
#include "aerie/autonomy/landing_autopilot.hpp"
#include "aerie/autonomy/master.hpp"
#include "aerie/autonomy/mission_autopilot.hpp"
#include "aerie/autonomy/storage.hpp"
#include "aerie/autonomy/takeoff_autopilot.hpp"
#include "aerie/guidance/geofence.hpp"

namespace aerie::autonomy {

struct EngineConfig {
  AutonomyParams params;
  Planner planner;
  /// The mission, planned relative to home (placed at home when flown).
  std::shared_ptr<const guidance::Trajectory> mission;
  bool cyclic = false;
  /// Where the mission may fly, relative to home (null or empty: anywhere).
  std::shared_ptr<const guidance::Geofence> geofence;
  /// The mission's name and the landing station's version of it (0: the
  /// mission the vehicle was started with), recorded with every flight.
  std::string mission_name;
  int mission_version = 0;
  /// The surveyed station: where B rests on the pad and the landing point,
  /// used when the storage holds none yet (the first start).
  Eigen::Vector3d surveyed_home_p_WB = Eigen::Vector3d::Zero();
  PadPrior surveyed_pad;
  double rest_height_m = 0.0;  ///< B above the landing surface at rest
  Eigen::Quaterniond q_BC = Eigen::Quaterniond::Identity();
  /// Stop flying once this many flights have been made (0: no limit).
  int max_flights = 0;
};

struct EventRecord {
  double t_s;
  std::string event;
  std::string from, to;
  std::string detail;  ///< why (a failure's reason), or empty
};

/// One flight as the engine saw it (the scorer adds the truth).
struct FlightRecord {
  int number = 0;
  double takeoff_s = 0.0, touchdown_s = -1.0;
  std::string outcome;  ///< pad, emergency, aborted (no touchdown on the pad), grounded
  double mission_s = 0.0, search_s = 0.0;
  double min_soc = 1.0;
  int approaches = 0;
  bool searched = false;
  /// The estimator's health flags at liftoff that forbid a takeoff ("" when
  /// clear, as the pre-flight check requires).
  std::string takeoff_health;
  /// The mission flown (EngineConfig::mission_name and mission_version).
  std::string mission_name;
  int mission_version = 0;
};

/// A mission the landing station handed the vehicle, already checked
/// against the vehicle's limits (runtime::check_mission).
struct MissionUpdate {
  std::shared_ptr<const guidance::Trajectory> mission;  ///< relative to home
  bool cyclic = false;
  std::shared_ptr<const guidance::Geofence> geofence;  ///< relative to home; null: none
  std::string name;
  int version = 0;
};

class Engine {
 public:
  /// `storage` may be null (no persistence: tests of the logic alone).
  /// A storage that holds a previous run resumes it: same home, same flight
  /// count, and the on-pad state it was in.
  static Result<std::unique_ptr<Engine>> create(EngineConfig config, Storage* storage);

  /// One 20 Hz tick.
  void step(const VehicleInputs& in, VehicleCommands& cmd);
  /// The operator's mission-end command: honoured on the pad, once the
  /// vehicle is charged (it then stays on the pad, the charger on).
  void command_mission_end() { end_requested_ = true; }
  /// The operator's pause (and the campaign not yet started): no new
  /// takeoff; the vehicle waits on the pad, charging.
  void set_paused(bool paused) { paused_ = paused; }
  [[nodiscard]] bool paused() const { return paused_; }
  /// A new mission, flown from the next takeoff on (paper §3: the vehicle
  /// receives updated mission plans while landed).
  void set_mission(MissionUpdate m) { pending_mission_ = std::move(m); }
  /// The mission the next flight flies: its name and version.
  [[nodiscard]] const std::string& mission_name() const {
    return pending_mission_ ? pending_mission_->name : c_.mission_name;
  }
  [[nodiscard]] int mission_version() const {
    return pending_mission_ ? pending_mission_->version : c_.mission_version;
  }
  /// Seconds to the next takeoff as far as the engine can tell (0: due now;
  /// while charging, from the charge rate seen so far), or -1 when none is
  /// in sight (flying, paused, ended, grounded, the charge rate not yet known).
  [[nodiscard]] double next_flight_s(Timestamp t) const;

  [[nodiscard]] MasterState state() const { return master_.state(); }
  /// The engine's view of the pack (charge, voltage).
  [[nodiscard]] const BatteryMonitor& battery() const { return battery_; }
  /// The events logged and not yet taken (all of them, if none were taken).
  [[nodiscard]] const std::vector<EventRecord>& events() const { return events_; }
  /// Moves out the events logged since the last call: a long run keeps
  /// them elsewhere (a file, the storage), not in the engine's memory.
  [[nodiscard]] std::vector<EventRecord> take_events();
  [[nodiscard]] const std::vector<FlightRecord>& flights() const { return flights_; }
  /// The last flight's record, and for one that has not ended (a crash, or
  /// the end of the run in the air) its lowest charge so far.
  [[nodiscard]] FlightRecord last_flight() const;
  [[nodiscard]] int flight_count() const { return flight_count_; }
  [[nodiscard]] const Eigen::Vector3d& home() const { return home_; }
  /// Takeoffs aborted on the pad in a row (0 after a liftoff).
  [[nodiscard]] int aborted_takeoffs() const { return takeoff_aborts_; }
  /// Why the vehicle is grounded, once it is.
  [[nodiscard]] const std::optional<std::string>& grounded_reason() const {
    return grounded_reason_;
  }
  /// The first storage error met (storage errors are reported, never ignored;
  /// the engine goes on flying on what it has in memory).
  [[nodiscard]] const std::optional<std::string>& storage_error() const { return storage_error_; }

 private:
  void step_state(const VehicleInputs& in, VehicleCommands& cmd);
  Engine(EngineConfig config, Storage* storage);
  Status resume();
  void raise(Event e, const VehicleInputs& in, VehicleCommands& cmd, std::string detail = {});
  /// The position is not held and the drift (reference to estimate) points
  /// away from home: a return would have to fly against it.
  [[nodiscard]] bool drifting_from_home(const VehicleInputs& in) const;
  void log(const VehicleInputs& in, const std::string& event, MasterState from, MasterState to,
           std::string detail = {});
  void enter(MasterState s, const VehicleInputs& in, VehicleCommands& cmd);
  void leave(MasterState s, VehicleCommands& cmd);
  void charging_step(const VehicleInputs& in, VehicleCommands& cmd);
  void standby_step(const VehicleInputs& in, VehicleCommands& cmd);
  /// On the pad, ready to go: take off, or charge first when the charge is short.
  void go(Event takeoff, const VehicleInputs& in, VehicleCommands& cmd);
  /// A takeoff stopped on the pad: standby and a retry, or grounded when persistent.
  void takeoff_stopped(const std::string& reason, const VehicleInputs& in, VehicleCommands& cmd);
  void lifted_off(const VehicleInputs& in);
  [[nodiscard]] double backoff_s(int aborts) const;
  void check(Status s);
  /// Opens the record of flight `number` (takeoff_s < 0: before a restart).
  void begin_flight(int number, double takeoff_s);
  /// Closes the current flight's record at a touchdown, once.
  void end_flight(const VehicleInputs& in, const char* outcome);
  void collect(Autopilot& a, const VehicleInputs& in, VehicleCommands& cmd);
  /// Steps an autopilot and raises `succeeded`/`failed` on its result; true
  /// when the master has moved on (or is about to).
  bool run(Autopilot& a, const char* what, Event succeeded, Event failed, const VehicleInputs& in,
           VehicleCommands& cmd);
  [[nodiscard]] LandingGoal landing_goal(double approach_altitude_m) const;
  /// Takes the pending mission, if any, as the one flown from now on.
  void adopt_pending_mission(const VehicleInputs& in);
  /// Logs the pause's changes.
  void log_pause(const VehicleInputs& in);
  /// Raises geofence_breach when the estimate leaves the mission's fence
  /// (once per excursion: re-armed after geofence_rearm_s back inside).
  void check_geofence(const VehicleInputs& in, VehicleCommands& cmd);

  EngineConfig c_;
  Storage* storage_;
  MasterStateMachine master_;
  TakeoffAutopilot takeoff_;
  MissionAutopilot mission_;
  LandingAutopilot landing_;
  EmergencyLander emergency_;
  BatteryMonitor battery_;
  BatteryPolicy policy_;
  HealthMonitor health_;
  std::vector<EventRecord> events_;
  std::vector<FlightRecord> flights_;
  Eigen::Vector3d home_;
  PadPrior pad_;
  int flight_count_ = 0;
  bool started_ = false, end_requested_ = false;
  bool paused_ = false, paused_logged_ = false;
  std::optional<MissionUpdate> pending_mission_;
  bool resumed_airborne_ = false;  ///< the storage says the vehicle was flying
  double soc_saved_s_ = -1e9;      ///< when the charge count was last stored
  double touchdown_t_ = 0.0;
  bool contact_ = false;
  /// The charge when the charger's current was first seen, and when: the
  /// charge rate for next_flight_s.
  double contact_soc_ = 0.0, contact_t_s_ = 0.0;
  int charge_retries_ = 0;
  int takeoff_aborts_ = 0;
  bool position_lost_ = false;   ///< this flight could not hold its position
  bool took_over_ = false;       ///< this flight's autopilot took over (companion mode)
  bool fence_breached_ = false;  ///< outside the geofence, or not back long enough
  std::optional<Timestamp> fence_inside_since_;
  double retry_at_s_ = 0.0;
  std::optional<std::string> storage_error_;
  /// The latest write's failure (cleared by a write that succeeds), and
  /// whether it is still to be logged as an event.
  std::optional<std::string> storage_failing_;
  bool storage_failure_unlogged_ = false;
  std::optional<std::string> grounded_reason_;
};

}  // namespace aerie::autonomy
