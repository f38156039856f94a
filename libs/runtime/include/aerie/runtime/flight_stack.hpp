#pragma once
/// One vehicle stack on the lockstep scheduler (docs/architecture.md, "One
/// vehicle, wired"): sensors -> state source -> sequencer -> controllers ->
/// motors. The rate groups are
///   guidance  20 Hz   pilot (who decides what to fly), sequencer, flatness
///   translation, attitude, body rate at the vehicle file's control rates,
/// the last one sending rotor speeds to the vehicle (vehicle::Vehicle: the
/// simulator, or any other vehicle behind the boundary). The pilot -- the
/// scripted flight of `aerie fly`, or the autonomy engine of `aerie sim`
/// (runtime::Onboard) -- only appends trajectories to the sequencer and arms
/// or disarms the motors.

#include <functional>

#include "aerie/control/control_params.hpp"
#include "aerie/control/flight_controller.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/guidance/sequencer.hpp"
#include "aerie/runtime/state_source.hpp"
#include "aerie/vehicle/vehicle.hpp"

namespace aerie::runtime {

inline constexpr double kGuidanceRateHz = 20.0;  // paper §5 and §7

class FlightStack {
 public:
  using Pilot = std::function<void(Timestamp)>;

  /// The controllers' parameters are all the stack reads of the vehicle file.
  FlightStack(const control::ControlParams& control, vehicle::Vehicle& vehicle,
              Scheduler& scheduler, StateSource& state);

  /// Stepped at the guidance rate, before the sequencer.
  void set_pilot(Pilot pilot) { pilot_ = std::move(pilot); }

  [[nodiscard]] guidance::Sequencer& sequencer() { return sequencer_; }
  [[nodiscard]] control::FlightController& controller() { return controller_; }
  [[nodiscard]] const control::FlightController& controller() const { return controller_; }
  /// The latest reference published by the guidance group.
  [[nodiscard]] const msgs::TrajectoryPoint& reference() const { return reference_; }
  /// The latest state estimate the controllers used.
  [[nodiscard]] const msgs::StateEstimate& state() const { return state_; }
  [[nodiscard]] StateSource& state_source() { return state_source_; }

  /// Flies `ref` from this guidance step on, in place of the sequencer's
  /// reference (the sequencer must be idle): the stack as an autopilot that
  /// follows an outside setpoint (runtime/autopilot_sitl.hpp). Called by the
  /// pilot, before the step's feed-forward is derived from it.
  void hold_reference(const msgs::TrajectoryPoint& ref) { reference_ = ref; }

  /// Spins the motors up at idle (loops off), arms with the loops reset to
  /// the current state, or disarms.
  void arm_idle() { controller_.arm_idle(); }
  void arm(Timestamp t);
  void disarm();

 private:
  void guidance_tick(Timestamp t);
  void translation_tick(Timestamp t);
  void attitude_tick(Timestamp t);
  void rate_tick(Timestamp t);

  double gravity_mps2_;
  vehicle::Vehicle& io_;
  StateSource& state_source_;
  control::FlightController controller_;
  guidance::Sequencer sequencer_;
  Pilot pilot_;
  msgs::TrajectoryPoint reference_;
  Eigen::Vector3d w_ff_B_ = Eigen::Vector3d::Zero();
  msgs::StateEstimate state_;
  Duration translation_dt_, attitude_dt_;
};

}  // namespace aerie::runtime
