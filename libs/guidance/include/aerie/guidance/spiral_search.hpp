#pragma once
/// Spiral grid search (paper §7.5): when no tag of the landing bundle is in
/// view on return, the vehicle flies a square spiral around the expected pad
/// position at a search altitude. Neighbouring parallel passes are spaced by
/// the camera's ground footprint times (1 - overlap), so consecutive sweeps
/// overlap and no ground is left unseen.

#include <Eigen/Core>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/trajectory.hpp"

namespace aerie::guidance {

struct SpiralSearchParams {
  friend bool operator==(const SpiralSearchParams&, const SpiralSearchParams&) = default;
  double altitude_m = 6.0;     ///< search altitude above the pad [m]
  double footprint_m = 8.0;    ///< ground width seen by the camera at that altitude [m]
  double overlap = 0.3;        ///< fraction of the footprint shared by adjacent passes
  double max_radius_m = 12.0;  ///< half-width of the square to cover [m]
  double speed_mps = 1.0;
};

/// Ground width covered by a downward camera with field of view `fov_rad`
/// (use the narrower image axis) at height `height_m`.
[[nodiscard]] double camera_footprint_m(double height_m, double fov_rad);

/// Leg spacing of the spiral [m].
[[nodiscard]] double spiral_spacing_m(const SpiralSearchParams& p);

/// The corners of the square spiral around `center_W` (its z is the pad's
/// height; the spiral flies `altitude_m` above it), starting at the centre,
/// with legs of 1, 1, 2, 2, 3, 3, ... spacings, until the square of half-width
/// `max_radius_m` is covered.
[[nodiscard]] std::vector<Eigen::Vector3d> spiral_waypoints(const Eigen::Vector3d& center_W,
                                                            const SpiralSearchParams& p);

/// The spiral as a trajectory: starts and ends at rest, straight passes,
/// corners cut by at most a quarter of the spacing, constant `yaw`.
[[nodiscard]] Result<Trajectory> build_spiral_search(const Eigen::Vector3d& center_W, double yaw,
                                                     const SpiralSearchParams& p,
                                                     const VehicleLimits& limits,
                                                     const PlannerParams& planner);

}  // namespace aerie::guidance
