#include "aerie/guidance/geofence.hpp"

#include <cmath>

namespace aerie::guidance {
namespace {

// Even-odd rule: a ray from p towards +x crosses the boundary an odd number
// of times when p is inside.
bool inside(const FencePolygon& poly, const Eigen::Vector2d& p) {
  const auto& v = poly.vertices_W;
  bool in = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const bool straddles = (v[i].y() > p.y()) != (v[j].y() > p.y());
    if (straddles) {
      const double x_cross =
          v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x_cross) in = !in;
    }
  }
  return in;
}

bool inside(const FenceCircle& c, const Eigen::Vector2d& p) {
  return (p - c.center_W).norm() <= c.radius_m;
}

}  // namespace

bool Geofence::contains(const Eigen::Vector2d& p_W) const {
  bool any_inclusion = false, in_inclusion = false;
  auto zone = [&](bool inclusion, bool in) {
    if (inclusion) {
      any_inclusion = true;
      in_inclusion = in_inclusion || in;
      return true;
    }
    return !in;  // inside an exclusion zone: not allowed
  };
  for (const FencePolygon& p : polygons) {
    if (p.vertices_W.size() >= 3 && !zone(p.inclusion, inside(p, p_W))) return false;
  }
  for (const FenceCircle& c : circles) {
    if (!zone(c.inclusion, inside(c, p_W))) return false;
  }
  return !any_inclusion || in_inclusion;
}

std::optional<double> first_exit(const Geofence& fence, const Trajectory& trajectory, double dt_s) {
  if (fence.empty() || trajectory.empty() || !(dt_s > 0.0)) return std::nullopt;
  const double T = trajectory.duration();
  const auto steps = static_cast<long>(std::ceil(T / dt_s));
  for (long k = 0; k <= steps; ++k) {
    const double t = std::min(T, static_cast<double>(k) * dt_s);
    if (!fence.contains(trajectory.sample(t).p_WB.head<2>())) return t;
  }
  return std::nullopt;
}

}  // namespace aerie::guidance
