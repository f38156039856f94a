#pragma once
/// Takeoff autopilot (paper §7.3): from motors off on the charging pad to a
/// hover at the takeoff altitude.
///   motor check: motors at idle, each rotor's measured speed within the
///     tolerance of nominal; up to `attempts` tries, else the takeoff fails
///     with `Event::kMotorCheckFailed`;
///   a settling pause with the motors off (`settle_s`: the rotors spin down,
///     the landing gear stops bouncing), then the
///   estimator re-initialisation at the stored home (after charging, the
///     estimate has been off with the navigation sensors); it needs the
///     vehicle still for a moment, which a gust rocking it on its feet can
///     prevent, so a timeout is retried after a pause (`estimator_attempts`
///     in all) before the takeoff fails;
///   velocity-controlled vertical climb to the takeoff altitude.
/// The home position is the goal: the engine read it from permanent storage
/// (or saved it there on the very first takeoff) before starting this.
/// A "hop" (relanding on a pad that gives no charge current) skips the check
/// and the re-initialisation and climbs to the hop height.
/// Companion mode (`TakeoffParams::autopilot_arms`): the autopilot's estimate
/// must be valid and the companion's own checks pass (waited for up to
/// `arm_timeout_s`, then the takeoff fails with their reason, nothing asked
/// of the autopilot), the autopilot is asked to arm, and the climb is planned
/// from where the vehicle is once it reports armed under offboard control
/// (within `arm_timeout_s`, else the takeoff fails).

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/autonomy/autopilot.hpp"

namespace aerie::autonomy {

struct TakeoffGoal {
  Eigen::Vector3d home_p_WB;  ///< where B rests on the pad
  double yaw = 0.0;
  bool hop = false;
  double altitude_m = 0.0;  ///< above home; 0: the configured takeoff altitude
};

class TakeoffAutopilot final : public Autopilot {
 public:
  TakeoffAutopilot(const TakeoffParams& p, Planner planner) : p_(p), planner_(std::move(planner)) {}

  void start(const TakeoffGoal& goal, Timestamp t);
  void step(const VehicleInputs& in, VehicleCommands& cmd) override;
  [[nodiscard]] int motor_check_attempts() const { return attempts_; }
  /// Whether the climb has been commanded (the vehicle leaves the pad).
  [[nodiscard]] bool lifted() const { return lifted_; }

 private:
  enum class Phase {
    kSpinUp,
    kCheck,
    kPause,
    kSettle,
    kReinit,
    kWaitEstimator,
    kEstimatorPause,
    kArm,
    kWaitArmed,
    kClimb
  };
  void to(Phase p, Timestamp t);
  void climb(const VehicleInputs& in, VehicleCommands& cmd);

  TakeoffParams p_;
  Planner planner_;
  TakeoffGoal goal_;
  Phase phase_ = Phase::kSpinUp;
  Timestamp since_;
  int attempts_ = 0;
  int estimator_attempts_ = 0;
  uint64_t climb_ = 0;
  bool lifted_ = false;
};

}  // namespace aerie::autonomy
