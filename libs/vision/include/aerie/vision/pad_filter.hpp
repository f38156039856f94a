#pragma once
/// The landing pad in the world: one measurement per image (T_WP =
/// T_WB(t_image) T_BC T_CP), smoothed by a recursive least squares filter
/// (paper §4.1) of position and yaw -- the pad is level, so its attitude is a
/// pure yaw. Each measurement is weighted by its own variance (from the PnP
/// covariance carried into the world frame), and a forgetting factor lets the
/// estimate follow a slow drift of the vehicle's own navigation frame.

#include <Eigen/Core>
#include <optional>

#include "aerie/core/params.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/msgs/pad_estimate.hpp"
#include "aerie/vision/bundle_pose.hpp"

namespace aerie::vision {

/// One world-frame pad measurement.
struct PadMeasurement {
  Timestamp t;
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  ///< x y z [m^2], yaw [rad^2]
};

/// T_WP and its covariance from the vehicle pose at the image time, the camera
/// extrinsics and the bundle pose.
[[nodiscard]] PadMeasurement pad_in_world(Timestamp t, const geometry::Pose& T_WB,
                                          const geometry::Pose& T_BC, const BundlePose& bundle);

struct PadFilterParams {
  friend bool operator==(const PadFilterParams&, const PadFilterParams&) = default;
  double forgetting = 0.98;  ///< per update, 1 = none
  int min_measurements = 10;
  double converged_position_m = 0.03;  ///< 1-sigma, horizontal
  double converged_yaw_rad = 0.035;    ///< 1-sigma (2 degrees)

  [[nodiscard]] static PadFilterParams read(const params::Reader& r);
};

class PadFilter {
 public:
  explicit PadFilter(const PadFilterParams& p = {}) : p_(p) {}

  void update(const PadMeasurement& m);
  void reset();
  /// The vehicle's own position estimate was corrected by `d_W` (a pad fix
  /// re-localised it): the pad, measured from that estimate, moves with it.
  void shift(const Eigen::Vector3d& d_W);

  [[nodiscard]] bool initialised() const { return n_ > 0; }
  [[nodiscard]] const Eigen::Vector3d& p_WP() const { return p_WP_; }
  [[nodiscard]] double yaw() const { return yaw_; }
  [[nodiscard]] geometry::Pose T_WP() const;
  [[nodiscard]] const Eigen::Matrix4d& covariance() const { return P_; }
  [[nodiscard]] int measurements() const { return n_; }
  /// Enough measurements and small enough uncertainty to land on.
  [[nodiscard]] bool converged() const;
  /// The estimate as a plain message (what the autonomy engine reads).
  [[nodiscard]] msgs::PadEstimate estimate() const {
    return {initialised(), converged(), p_WP_, yaw_};
  }

 private:
  PadFilterParams p_;
  Eigen::Vector3d p_WP_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity();
  int n_ = 0;
};

/// Landing alignment (paper §4.1.2, eqs. q_align and p_align): the body pose
/// that puts the camera straight above the landing frame, looking down (the
/// desired camera attitude in P is a 180-degree rotation about x), at height
/// `h_align` above the pad:
///   q_align = (q_cdes^l (x) q_b^c)^-1 (x) q_w^l,yaw,
///   p_align = p_w^l + (h_align - p_w,z^l) e_z,
/// written here as R_WB = R_WP,yaw R_PC,des R_CB. Only its yaw is flyable
/// (the body stays level); `yaw_of(q_WB)` gives it.
struct AlignedPose {
  Eigen::Vector3d p_WB;
  Eigen::Quaterniond q_WB;
};
[[nodiscard]] AlignedPose landing_alignment(const Eigen::Vector3d& p_WP, double yaw_WP,
                                            const Eigen::Quaterniond& q_BC, double h_align);

}  // namespace aerie::vision
