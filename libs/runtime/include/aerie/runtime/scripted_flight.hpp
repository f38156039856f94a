#pragma once
/// The scripted pilot of `aerie fly`: one flight with no decisions, the
/// scaffold the autonomy engine replaces (paper §7.3-7.5 in their simplest
/// form):
///   arm on the pad -> velocity-commanded vertical climb to the takeoff
///   altitude -> transfer to the mission start -> the mission (once) ->
///   transfer back above home at the approach altitude -> constant-velocity
///   descent onto home -> touchdown (control::LandDetector: the paper's
///   height and speed rule, or stopped with low thrust) -> motors off.
/// An invalid state estimate hands over to the emergency landing controller.
/// A position it cannot hold (autonomy::PositionHoldMonitor: a wind beyond
/// the vehicle's limit) ends the flight where it is: straight down at the
/// emergency lander's wind descent speed, and the flight says so.

#include <string>

#include "aerie/autonomy/position_hold.hpp"
#include "aerie/control/land_detector.hpp"
#include "aerie/guidance/trajectory.hpp"
#include "aerie/runtime/flight_stack.hpp"
#include "aerie/runtime/vehicle_config.hpp"

namespace aerie::runtime {

struct ScriptedFlightParams {
  double arm_delay_s = 1.0;         ///< on the pad, motors idle, before the climb
  double takeoff_altitude_m = 3.0;  ///< above home
  double climb_speed_mps = 1.0;
  double approach_altitude_m = 4.0;  ///< above home, before the final descent
  double descent_speed_mps = 0.5;
  double touchdown_height_m = 0.3;   ///< paper §7.5
  double touchdown_speed_mps = 0.1;  ///< paper §7.5
};

enum class FlightPhase {
  kOnPad,
  kClimb,
  kToMission,
  kMission,
  kReturn,
  kDescent,
  kLanded,
  kEmergency
};
[[nodiscard]] const char* to_string(FlightPhase p);

class ScriptedFlight {
 public:
  /// `vehicle` (its limits, planner and position-hold settings) outlives the flight.
  ScriptedFlight(FlightStack& stack, const VehicleConfig& vehicle, guidance::Trajectory mission,
                 ScriptedFlightParams params);

  /// Called at the guidance rate.
  void step(Timestamp t);

  [[nodiscard]] FlightPhase phase() const { return phase_; }
  [[nodiscard]] bool done() const { return phase_ == FlightPhase::kLanded; }
  [[nodiscard]] const Eigen::Vector3d& home() const { return home_; }
  /// Why the flight stopped early ("" when it went as planned).
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// False once the vehicle could not hold its position.
  [[nodiscard]] bool position_held() const { return position_held_; }
  /// True once the mission's last waypoint was reached.
  [[nodiscard]] bool mission_flown() const { return mission_flown_; }

 private:
  void start_segment(std::shared_ptr<const guidance::Trajectory> t, FlightPhase next);
  [[nodiscard]] bool segment_done() const;
  void fail(const std::string& why);
  /// The position cannot be held: down where it is.
  void land_in_place();

  FlightStack& stack_;
  const VehicleConfig& vehicle_;
  guidance::Trajectory mission_;
  ScriptedFlightParams p_;
  FlightPhase phase_ = FlightPhase::kOnPad;
  Eigen::Vector3d home_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;
  uint64_t segment_ = 0;
  std::optional<Timestamp> armed_at_;
  std::string failure_;
  control::LandDetector land_detector_;  // against home_, B's rest position on the pad
  autonomy::PositionHoldMonitor hold_;
  bool position_held_ = true;
  bool mission_flown_ = false;
};

}  // namespace aerie::runtime
