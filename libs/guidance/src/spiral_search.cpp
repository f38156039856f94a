#include "aerie/guidance/spiral_search.hpp"

#include <cmath>

#include "aerie/guidance/mission.hpp"

namespace aerie::guidance {

double camera_footprint_m(double height_m, double fov_rad) {
  return 2.0 * height_m * std::tan(0.5 * fov_rad);
}

double spiral_spacing_m(const SpiralSearchParams& p) {
  return p.footprint_m * (1.0 - p.overlap);
}

std::vector<Eigen::Vector3d> spiral_waypoints(const Eigen::Vector3d& center_W,
                                              const SpiralSearchParams& p) {
  const double d = spiral_spacing_m(p);
  const Eigen::Vector3d start = center_W + Eigen::Vector3d(0, 0, p.altitude_m);
  std::vector<Eigen::Vector3d> out{start};
  // Directions east, north, west, south; the leg length grows every two legs.
  const Eigen::Vector3d dirs[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  Eigen::Vector3d cur = start;
  // After leg L, an east leg (L % 4 == 0, L > 0), all four sides of the square
  // of half-width (L / 4) d have been flown. The camera sees half a footprint
  // beyond the path, less the corner cut (a quarter spacing, see below).
  for (int leg = 0;; ++leg) {
    const int spans = leg / 2 + 1;
    cur += dirs[leg % 4] * (spans * d);
    out.push_back(cur);
    const double ring = (leg / 4) * d;
    if (leg > 0 && leg % 4 == 0 && ring + 0.5 * p.footprint_m - 0.25 * d >= p.max_radius_m) {
      break;
    }
  }
  return out;
}

Result<Trajectory> build_spiral_search(const Eigen::Vector3d& center_W, double yaw,
                                       const SpiralSearchParams& p, const VehicleLimits& limits,
                                       const PlannerParams& planner) {
  if (!(p.footprint_m > 0.0) || !(p.overlap >= 0.0 && p.overlap < 1.0) || !(p.max_radius_m > 0.0) ||
      !(p.speed_mps > 0.0) || !(p.altitude_m > 0.0)) {
    return Error{
        "spiral search: footprint, radius, speed and altitude must be > 0 and overlap "
        "in [0, 1)"};
  }
  MissionSpec spec;
  spec.name = "spiral-search";
  spec.cruise_speed_mps = p.speed_mps;
  spec.corner_tolerance_m = 0.25 * spiral_spacing_m(p);
  spec.yaw_rad = yaw;
  for (const auto& c : spiral_waypoints(center_W, p)) spec.waypoints.push_back({c, 0.0, {}});
  return build_mission_trajectory(spec, limits, planner);
}

}  // namespace aerie::guidance
