#pragma once
/// One vehicle stack on the lockstep scheduler (docs/architecture.md, "One
/// vehicle, wired"): sensors -> state source -> sequencer -> flight control.
/// The stack's own rate group is
///   guidance  20 Hz   pilot (who decides what to fly), sequencer, and the
///                     reference handed to the flight control,
/// and the flight control flies that reference (runtime::FlightControl):
/// aerie's own controllers on the motors (runtime::MotorControl, with rate
/// groups of its own), or an autopilot given setpoints. The pilot -- the
/// scripted flight of `aerie fly`, or the autonomy engine of `aerie sim`
/// (runtime::Onboard) -- only appends trajectories to the sequencer and arms
/// or disarms through the flight control.

#include <functional>
#include <memory>

#include "aerie/control/control_params.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/guidance/sequencer.hpp"
#include "aerie/runtime/flight_control.hpp"
#include "aerie/runtime/state_source.hpp"
#include "aerie/vehicle/vehicle.hpp"

namespace aerie::runtime {

class FlightStack {
 public:
  using Pilot = std::function<void(Timestamp)>;

  /// The full stack: aerie's controllers on `vehicle`'s motors. The
  /// controllers' parameters are all the stack reads of the vehicle file.
  FlightStack(const control::ControlParams& control, vehicle::Vehicle& vehicle,
              Scheduler& scheduler, StateSource& state);
  /// The stack over another flight control (which outlives it).
  FlightStack(FlightControl& control, Scheduler& scheduler, StateSource& state);

  /// Stepped at the guidance rate, before the sequencer.
  void set_pilot(Pilot pilot) { pilot_ = std::move(pilot); }

  [[nodiscard]] guidance::Sequencer& sequencer() { return sequencer_; }
  [[nodiscard]] FlightControl& control() { return *control_; }
  [[nodiscard]] const FlightControl& control() const { return *control_; }
  /// The latest reference published by the guidance group.
  [[nodiscard]] const msgs::TrajectoryPoint& reference() const { return reference_; }
  /// Flies `ref` from this guidance step on, in place of the sequencer's
  /// reference (the sequencer must be idle): the stack as an autopilot that
  /// follows an outside setpoint (runtime/autopilot_sitl.hpp). Called by the
  /// pilot, before the step hands the reference on.
  void hold_reference(const msgs::TrajectoryPoint& ref) { reference_ = ref; }
  /// The latest state estimate the flight control used.
  [[nodiscard]] const msgs::StateEstimate& state() const { return control_->state(); }
  [[nodiscard]] StateSource& state_source() { return state_source_; }

  /// Spins the motors up at idle (loops off), arms with the loops reset to
  /// the current state, or disarms.
  void arm_idle() { control_->arm_idle(); }
  void arm(Timestamp t) { control_->arm(t); }
  void disarm() { control_->disarm(); }

 private:
  void add_guidance(Scheduler& scheduler);
  void guidance_tick(Timestamp t);

  StateSource& state_source_;
  std::unique_ptr<FlightControl> owned_;  // the full stack's MotorControl
  FlightControl* control_ = nullptr;
  guidance::Sequencer sequencer_;
  Pilot pilot_;
  msgs::TrajectoryPoint reference_;
};

}  // namespace aerie::runtime
