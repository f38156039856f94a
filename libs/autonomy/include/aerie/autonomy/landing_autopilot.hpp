#pragma once
/// Landing autopilot (paper §7.5): from a hover near the pad to motors off on
/// the charging surface.
///   return      transfer to the stored home at the approach altitude;
///   look        camera on: is a tag of the bundle in view?
///   search      if not, the spiral grid search (§5) until one is;
///   converge    hover while the RLS pad estimate converges (§4.1);
///   align       yaw and position over the landing point at h_align
///               (§4.1.2, eqs. q_align, p_align);
///   descend     constant-velocity descent through the landing point;
///               touchdown when the height above the pad < 0.3 m and
///               |v_z| < 0.1 m/s (control::LandDetector); motors off.
/// Beyond the paper: at the decision height, if the lateral error to the
/// landing point exceeds the tolerance, the approach is aborted, the vehicle
/// climbs back to h_align and tries again (`max_approaches` in all). A pad
/// lost from view for `pad_lost_s` during converge/align/descend above the
/// decision height also restarts the approach. A descent line that ends
/// without a touchdown (the pad estimate moved after it was planned) is
/// aborted after `touchdown_timeout_s`. With the camera failing (too few
/// frames) the vehicle does not look or search blind: it holds, up to
/// `camera_wait_s`, for the frames to return.

#include <optional>

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/autonomy/autopilot.hpp"
#include "aerie/control/land_detector.hpp"

namespace aerie::autonomy {

struct LandingGoal {
  Eigen::Vector3d home_p_WB;   ///< where B rests on the pad (stored)
  Eigen::Vector3d pad_p_WP;    ///< the landing point (stored prior)
  double pad_yaw = 0.0;        ///< the pad's yaw (stored prior)
  double rest_height_m = 0.0;  ///< B above the landing surface at rest
  Eigen::Quaterniond q_BC = Eigen::Quaterniond::Identity();  ///< camera mounting
  double approach_altitude_m = 0.0;                          ///< above home; 0: the configured one
};

class LandingAutopilot final : public Autopilot {
 public:
  LandingAutopilot(const LandingParams& p, Planner planner);

  void start(const LandingGoal& goal, Timestamp t);
  void step(const VehicleInputs& in, VehicleCommands& cmd) override;
  void abort(VehicleCommands& cmd) override;

  [[nodiscard]] int approaches() const { return approaches_; }
  [[nodiscard]] bool searched() const { return searched_; }
  [[nodiscard]] double search_s() const { return search_s_; }
  /// The health monitor's camera_rate_low, given before each step.
  void set_camera_failing(bool failing) { camera_failing_ = failing; }

 private:
  enum class Phase { kReturn, kLook, kSearch, kConverge, kAlign, kSettle, kDescend, kClimbBack };
  void to(Phase p, Timestamp t);
  [[nodiscard]] bool tag_seen_since(const VehicleInputs& in, Timestamp since) const;
  [[nodiscard]] bool pad_lost(const VehicleInputs& in) const;
  void restart_approach(const VehicleInputs& in, VehicleCommands& cmd, const std::string& why);
  [[nodiscard]] Eigen::Vector3d landing_point_B(const VehicleInputs& in) const;

  LandingParams p_;
  Planner planner_;
  LandingGoal goal_;
  Phase phase_ = Phase::kReturn;
  Timestamp since_;
  Timestamp last_step_;  // the last step's time (its start's, before the first)
  uint64_t element_ = 0;
  int approaches_ = 0;
  bool searched_ = false;
  double search_s_ = 0.0;
  double align_yaw_ = 0.0;
  Eigen::Vector3d align_p_WB_ = Eigen::Vector3d::Zero();
  control::LandDetector land_detector_;
  std::optional<Timestamp> descent_ended_;  // when the descent line ended without a touchdown
  bool camera_failing_ = false;
  double blind_s_ = 0.0;  // held in look for a failing camera
};

}  // namespace aerie::autonomy
