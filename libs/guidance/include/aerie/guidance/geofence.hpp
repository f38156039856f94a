#pragma once
/// A geofence (docs/mission-file.md, "Geofence"): inclusion and exclusion
/// polygons and circles in the horizontal plane of home's ENU frame, as a
/// QGroundControl plan's `geoFence` holds them. As in PX4's geofence, a
/// position is inside the fence when it lies within at least one inclusion
/// zone (if there are any) and within no exclusion zone; altitude is not
/// fenced.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "aerie/guidance/trajectory.hpp"

namespace aerie::guidance {

struct FencePolygon {
  bool inclusion = true;
  std::vector<Eigen::Vector2d> vertices_W;  ///< ENU metres from home, at least 3
};

struct FenceCircle {
  bool inclusion = true;
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();  ///< ENU metres from home
  double radius_m = 0.0;
};

struct Geofence {
  std::vector<FencePolygon> polygons;
  std::vector<FenceCircle> circles;

  [[nodiscard]] bool empty() const { return polygons.empty() && circles.empty(); }
  /// Whether the horizontal position `p_W` (metres from home) is allowed.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p_W) const;
};

/// The first time [s] at which `trajectory` (placed relative to home),
/// sampled every `dt_s`, is outside `fence`; none if it never is.
[[nodiscard]] std::optional<double> first_exit(const Geofence& fence, const Trajectory& trajectory,
                                               double dt_s);

}  // namespace aerie::guidance
