#pragma once
/// Translation control (paper §6): a pre-filtered two-degree-of-freedom PID
/// that turns the trajectory reference into a thrust vector.
///
///  - Prefilter (reference model): a third-order filter with a triple pole at
///    w_f, driven by the reference and its derivatives,
///      j_f = j_ref + k1 (a_ref - a_f) + k2 (v_ref - v_f) + k3 (p_ref - p_f),
///    so a smooth, consistent trajectory passes through without lag, while a
///    step in the reference (or a reference far from the vehicle) is smoothed
///    into a response without overshoot. w_f places the reference-to-position
///    bandwidth at `translation_bandwidth_radps` (-3 dB of (w_f/(s+w_f))^3 is
///    0.51 w_f).
///  - PID on the filtered reference with feed-forward acceleration,
///      a = a_f + Kp (p_f - p) + Kd (v_f - v) + Ki int(p_f - p),
///    gains from a triple pole at `translation_feedback_radps`
///    (Kd = 3w, Kp = 3w^2, Ki = w^3); the integrator is clamped and frozen
///    while the output saturates (anti-windup).
///  - The thrust vector a + g e_z is limited to a cone of `tilt_max` about the
///    vertical (the paper's 20 degrees), keeping the vertical component.
///
/// The controller takes dt and never reads a clock.

#include <Eigen/Core>
#include <optional>

#include "aerie/control/control_params.hpp"
#include "aerie/msgs/control_setpoints.hpp"
#include "aerie/msgs/state_estimate.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::control {

class TranslationController {
 public:
  explicit TranslationController(const ControlParams& p);

  /// Starts the prefilter at the vehicle's state and empties the integrator.
  void reset(const msgs::StateEstimate& s);

  /// One step: the attitude set-point (thrust vector and yaw; the caller adds
  /// the feed-forward body rates) for the reference and the current state.
  [[nodiscard]] msgs::AttitudeSetpoint update(const msgs::TrajectoryPoint& ref,
                                              const msgs::StateEstimate& s, double dt);

  [[nodiscard]] bool saturated() const { return saturated_; }
  [[nodiscard]] const Eigen::Vector3d& integral() const { return integral_; }
  [[nodiscard]] const Eigen::Vector3d& filtered_position() const { return p_f_; }
  [[nodiscard]] const Eigen::Vector3d& filtered_acceleration() const { return a_f_; }

  /// Limits a thrust vector to the tilt cone and the vertical clamp.
  [[nodiscard]] Eigen::Vector3d limit(const Eigen::Vector3d& thrust_W, bool* saturated) const;

 private:
  void propagate_prefilter(const msgs::TrajectoryPoint& ref, double dt);

  ControlParams p_;
  double kp_, kd_, ki_;
  double k1_, k2_, k3_;
  Eigen::Vector3d p_f_ = Eigen::Vector3d::Zero(), v_f_ = Eigen::Vector3d::Zero(),
                  a_f_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  bool saturated_ = false;
  bool initialised_ = false;
  std::optional<msgs::TrajectoryPoint> last_ref_;
  Eigen::Matrix3d phi_ = Eigen::Matrix3d::Identity();
  double phi_dt_ = -1.0;
};

}  // namespace aerie::control
