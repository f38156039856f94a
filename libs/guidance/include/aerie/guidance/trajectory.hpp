#pragma once
/// A trajectory is a chain of pieces, each a 9th-order polynomial per axis of
/// W and one for yaw (paper §5, "trajectory segments"). Transfers, constant
/// velocity cruise and hover are all pieces of this one form, so sampling is
/// uniform and joints are smooth up to snap by construction.

#include <array>
#include <vector>

#include "aerie/guidance/polynomial.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::guidance {

enum class PieceKind {
  kTransfer,  ///< velocity change (fillet, start, stop, free transfer)
  kCruise,    ///< constant velocity on the straight line between two waypoints
  kHover,     ///< at rest at a waypoint
};

struct Piece {
  double t0 = 0.0;                      ///< start within the trajectory [s]
  std::array<Polynomial9, 4> channels;  ///< x_W, y_W, z_W [m] and yaw [rad]
  PieceKind kind = PieceKind::kTransfer;
  /// The waypoint this piece belongs to: the corner or stop for a transfer, the
  /// hover waypoint, or the waypoint a cruise segment starts from; -1 if none.
  int waypoint = -1;

  [[nodiscard]] double duration() const { return channels[0].duration(); }
  [[nodiscard]] double t1() const { return t0 + duration(); }
};

class Trajectory {
 public:
  /// Appends a piece starting where the trajectory currently ends in time. All
  /// four channels must have the same duration.
  void append(const std::array<Polynomial9, 4>& channels, PieceKind kind, int waypoint = -1);

  /// Reserves room for `n` pieces (avoids regrowth when building long missions).
  void reserve(size_t n) { pieces_.reserve(n); }

  [[nodiscard]] double duration() const { return pieces_.empty() ? 0.0 : pieces_.back().t1(); }
  [[nodiscard]] bool empty() const { return pieces_.empty(); }
  [[nodiscard]] const std::vector<Piece>& pieces() const { return pieces_; }

  /// The reference at time t [s] since the trajectory's start, clamped to
  /// [0, duration]. The returned point's `t` is left at zero; the sequencer
  /// stamps absolute time.
  [[nodiscard]] msgs::TrajectoryPoint sample(double t) const;
  /// Evaluates one piece at its local time (both sides of a joint can be compared).
  [[nodiscard]] static msgs::TrajectoryPoint evaluate(const Piece& piece, double t_local);

  /// The same trajectory moved by `offset_W` (e.g. a mission planned relative
  /// to home, flown from where home is).
  [[nodiscard]] Trajectory translated(const Eigen::Vector3d& offset_W) const;

  [[nodiscard]] msgs::TrajectoryPoint front() const { return sample(0.0); }
  [[nodiscard]] msgs::TrajectoryPoint back() const { return sample(duration()); }

 private:
  std::vector<Piece> pieces_;
};

}  // namespace aerie::guidance
