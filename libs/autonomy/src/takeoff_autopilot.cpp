#include "aerie/autonomy/takeoff_autopilot.hpp"

#include <cmath>
#include <sstream>

#include "aerie/autonomy/health_monitor.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::autonomy {

namespace {
const char* name(int phase) {
  static const char* kNames[] = {
      "motor_spin_up",  "motor_check",     "motor_pause", "motor_settle", "estimator_reinit",
      "estimator_wait", "estimator_pause", "arm",         "wait_armed",   "climb"};
  return kNames[phase];
}
}  // namespace

void TakeoffAutopilot::to(Phase p, Timestamp t) {
  phase_ = p;
  since_ = t;
  enter(name(static_cast<int>(p)));
}

void TakeoffAutopilot::start(const TakeoffGoal& goal, Timestamp t) {
  goal_ = goal;
  if (goal_.altitude_m <= 0.0) goal_.altitude_m = p_.altitude_m;
  attempts_ = 0;
  estimator_attempts_ = 0;
  lifted_ = false;
  begin("");
  // Companion mode: the autopilot has the motors and its own estimator.
  const Phase first = p_.autopilot_arms ? Phase::kWaitEstimator : Phase::kSpinUp;
  to(goal.hop ? Phase::kArm : first, t);
}

void TakeoffAutopilot::step(const VehicleInputs& in, VehicleCommands& cmd) {
  if (!active()) return;
  const double dwell = (in.t - since_).seconds();
  switch (phase_) {
    case Phase::kSpinUp:
      cmd.set_navigation_sensors(true);
      cmd.arm_idle();
      ++attempts_;
      to(Phase::kCheck, in.t);
      return;
    case Phase::kCheck: {
      // Measured by the rotors' zero crossings (the RPM sensor), once the
      // speed has settled.
      if (dwell < p_.spin_s || !in.rpm || (in.t - in.rpm->t).seconds() > 0.5) return;
      std::ostringstream bad;
      for (int i = 0; i < 4; ++i) {
        const double err = in.rpm->rpm[i] - p_.nominal_rpm;
        if (std::abs(err) > p_.tolerance_rpm) {
          bad << " motor " << i + 1 << " at " << std::lround(in.rpm->rpm[i]) << " rpm";
        }
      }
      cmd.disarm();
      if (bad.str().empty()) {
        to(Phase::kSettle, in.t);
      } else if (attempts_ >= p_.attempts) {
        emit(Event::kMotorCheckFailed);
        fail("motor check failed " + std::to_string(attempts_) + " times (nominal " +
             std::to_string(std::lround(p_.nominal_rpm)) + " rpm):" + bad.str());
      } else {
        to(Phase::kPause, in.t);
      }
      return;
    }
    case Phase::kPause:
      if (dwell >= 1.0) to(Phase::kSpinUp, in.t);
      return;
    case Phase::kSettle:
      // The rotors spin down and the landing gear stops bouncing before the
      // estimator's still period begins.
      if (dwell >= p_.settle_s) to(Phase::kReinit, in.t);
      return;
    case Phase::kReinit:
      // With the motors off: the estimator's still period must be still.
      cmd.reinitialise_estimator(goal_.home_p_WB);
      to(Phase::kWaitEstimator, in.t);
      return;
    case Phase::kWaitEstimator: {
      // Pre-flight: an initialised, valid estimate with every health flag clear.
      const std::string problems = preflight_problems(in.health);
      if (in.state.valid && problems.empty()) {
        to(Phase::kArm, in.t);
      } else if (dwell > p_.estimator_timeout_s) {
        if (++estimator_attempts_ < p_.estimator_attempts) {
          to(Phase::kEstimatorPause, in.t);
        } else {
          std::ostringstream why;
          why << "the estimator was not ready in " << estimator_attempts_ << " attempts of "
              << p_.estimator_timeout_s << " s (" << (problems.empty() ? "invalid" : problems)
              << ")";
          fail(why.str());
        }
      }
      return;
    }
    case Phase::kEstimatorPause:
      if (dwell >= p_.estimator_pause_s) to(Phase::kReinit, in.t);
      return;
    case Phase::kArm:
      if (!in.state.valid) return;
      // The companion's own checks pass before the autopilot is asked to
      // arm; they are waited for (a camera just connecting) up to the
      // arming time-out.
      if (p_.autopilot_arms && !in.companion_checks.empty()) {
        if (dwell > p_.arm_timeout_s)
          fail("the companion computer's pre-arm check failed: " + in.companion_checks);
        return;
      }
      cmd.arm(in.t);
      if (p_.autopilot_arms) {
        to(Phase::kWaitArmed, in.t);
      } else {
        climb(in, cmd);
      }
      return;
    case Phase::kWaitArmed:
      // Armed, and flying the stream (not idling on the pad in another mode).
      if (in.armed && !in.motors_idle && in.state.valid) {
        climb(in, cmd);
      } else if (dwell > p_.arm_timeout_s) {
        cmd.disarm();
        std::ostringstream why;
        why << "the autopilot did not arm under offboard control within " << p_.arm_timeout_s
            << " s";
        fail(why.str());
      }
      return;
    case Phase::kClimb:
      if (finished(in, climb_)) succeed("at " + std::to_string(goal_.altitude_m) + " m");
      return;
  }
}

// The climb from where the vehicle is to the goal's altitude above home,
// with the heading it has.
void TakeoffAutopilot::climb(const VehicleInputs& in, VehicleCommands& cmd) {
  goal_.yaw = geometry::yaw_of(in.state.q_WB);
  const Eigen::Vector3d from = in.state.p_WB;
  const Eigen::Vector3d top = goal_.home_p_WB + Eigen::Vector3d(0, 0, goal_.altitude_m);
  auto line = planner_.line(from, Eigen::Vector3d(from.x(), from.y(), top.z()), p_.climb_speed_mps,
                            goal_.yaw);
  if (!line) {
    cmd.disarm();
    fail("the climb cannot be planned within the vehicle limits");
    return;
  }
  climb_ = cmd.fly(line, guidance::ElementType::kSingle, "takeoff climb");
  lifted_ = true;
  if (!goal_.hop) emit(Event::kLiftoff);
  to(Phase::kClimb, in.t);
}

}  // namespace aerie::autonomy
