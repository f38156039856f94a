#include "aerie/guidance/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/core/check.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {

void Trajectory::append(const std::array<Polynomial9, 4>& channels, PieceKind kind, int waypoint) {
  for (const auto& c : channels) {
    AERIE_CHECK(std::abs(c.duration() - channels[0].duration()) < 1e-12,
                "the four channels of a trajectory piece last the same time");
  }
  Piece p;
  p.t0 = duration();
  p.channels = channels;
  p.kind = kind;
  p.waypoint = waypoint;
  pieces_.push_back(p);
}

msgs::TrajectoryPoint Trajectory::evaluate(const Piece& piece, double t_local) {
  msgs::TrajectoryPoint out;
  for (int axis = 0; axis < 3; ++axis) {
    const Derivatives d = piece.channels[axis].evaluate(t_local);
    out.p_WB[axis] = d[0];
    out.v_WB[axis] = d[1];
    out.a_WB[axis] = d[2];
    out.j_WB[axis] = d[3];
    out.s_WB[axis] = d[4];
  }
  const Derivatives yaw = piece.channels[3].evaluate(t_local);
  out.yaw = geometry::wrap_angle(yaw[0]);
  out.yaw_rate = yaw[1];
  out.yaw_accel = yaw[2];
  return out;
}

Trajectory Trajectory::translated(const Eigen::Vector3d& offset_W) const {
  Trajectory out = *this;
  for (Piece& piece : out.pieces_) {
    for (int k = 0; k < 3; ++k) piece.channels[k] = piece.channels[k].offset(offset_W[k]);
  }
  return out;
}

msgs::TrajectoryPoint Trajectory::sample(double t) const {
  AERIE_CHECK(!pieces_.empty(), "an empty trajectory has no sample");
  t = std::clamp(t, 0.0, duration());
  // The last piece whose start is <= t.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double value, const Piece& p) { return value < p.t0; });
  const Piece& piece = it == pieces_.begin() ? pieces_.front() : *std::prev(it);
  return evaluate(piece, std::min(t - piece.t0, piece.duration()));
}

}  // namespace aerie::guidance
