#include "aerie/runtime/flight_stack.hpp"

#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/motor_control.hpp"

namespace aerie::runtime {

FlightStack::FlightStack(const control::ControlParams& c, vehicle::Vehicle& vehicle,
                         Scheduler& scheduler, StateSource& state)
    : state_source_(state) {
  // The guidance group runs before the controllers' groups at every instant.
  add_guidance(scheduler);
  owned_ = std::make_unique<MotorControl>(c, vehicle, scheduler, state);
  control_ = owned_.get();
  reference_.p_WB = control_->state().p_WB;
  reference_.yaw = geometry::yaw_of(control_->state().q_WB);
}

FlightStack::FlightStack(FlightControl& control, Scheduler& scheduler, StateSource& state)
    : state_source_(state), control_(&control) {
  add_guidance(scheduler);
  const msgs::StateEstimate s = state_source_.estimate(scheduler.now());
  reference_.p_WB = s.p_WB;
  reference_.yaw = geometry::yaw_of(s.q_WB);
}

void FlightStack::add_guidance(Scheduler& scheduler) {
  scheduler.add(
      "stack.guidance", Duration::period_of(kGuidanceRateHz),
      [this](Timestamp t) { guidance_tick(t); }, scheduler.now());
}

void FlightStack::guidance_tick(Timestamp t) {
  if (pilot_) pilot_(t);
  if (!sequencer_.idle() || sequencer_.size() > 0) reference_ = sequencer_.step(t);
  control_->follow(t, reference_);
}

}  // namespace aerie::runtime
