#include "aerie/runtime/run_scoring.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace aerie::runtime {

using Eigen::Vector2d;

void RunScorer::touchdown(int number, const Eigen::Vector3d& p_WB, double gps_error_m) {
  if (truth_.count(number)) return;
  const Eigen::Rotation2Dd R(-pad_.yaw_rad);
  truth_[number] = {R * Vector2d(p_WB.x() - pad_.x_m, p_WB.y() - pad_.y_m), gps_error_m};
}

void RunScorer::track(int number, const Eigen::Vector3d& p_WB) {
  double& d = max_distance_m_[number];
  d = std::max(d, std::hypot(p_WB.x() - pad_.x_m, p_WB.y() - pad_.y_m));
}

ScoredFlight RunScorer::score(const autonomy::FlightRecord& f, bool crashed) const {
  ScoredFlight sf;
  sf.engine = f;
  if (auto it = max_distance_m_.find(f.number); it != max_distance_m_.end()) {
    sf.max_distance_m = it->second;
  }
  if (auto it = truth_.find(f.number); it != truth_.end()) {
    sf.has_touchdown = true;
    sf.touchdown_P = it->second.touchdown_P;
    sf.error_m = sf.touchdown_P.norm();
    sf.gps_error_m = it->second.gps_error_m;
  }
  if (crashed) {
    sf.outcome = "crash";
  } else if (f.outcome == "pad") {
    const double half = pad_.size_m / 2.0;
    const bool on = std::abs(sf.touchdown_P.x()) <= half && std::abs(sf.touchdown_P.y()) <= half;
    sf.outcome = on ? "pad" : "off_pad";
  } else if (f.outcome == "emergency") {
    sf.outcome = "emergency";
  } else {
    sf.outcome = "aborted";  // still flying when the run ended
  }
  return sf;
}

void RunScorer::count(const ScoredFlight& f) {
  if (f.outcome == "pad" || f.outcome == "off_pad") {
    touchdowns_.push_back(f.touchdown_P);
    ++(f.outcome == "pad" ? tally_.landed_on_pad : tally_.landed_off_pad);
  } else if (f.outcome == "emergency") {
    ++tally_.emergency_landings;
  } else if (f.outcome == "crash") {
    ++tally_.crashes;
  }
  if (f.engine.searched) ++tally_.searches;
}

RunTally RunScorer::tally() const {
  RunTally t = tally_;
  if (const auto e = landing_error_2sigma(touchdowns_)) {
    t.landing_error_2sigma_major_m = e->major_m;
    t.landing_error_2sigma_minor_m = e->minor_m;
  }
  return t;
}

autonomy::FlightRecord merge(const autonomy::FlightRecord& earlier,
                             const autonomy::FlightRecord& later) {
  autonomy::FlightRecord f = later;
  if (later.takeoff_s < 0.0) {
    f.takeoff_s = earlier.takeoff_s;
    f.takeoff_health = earlier.takeoff_health;
    f.mission_name = earlier.mission_name;
    f.mission_version = earlier.mission_version;
  }
  f.mission_s = std::max(later.mission_s, earlier.mission_s);
  f.min_soc = std::min(later.min_soc, earlier.min_soc);
  return f;
}

std::optional<LandingEllipse> landing_error_2sigma(const std::vector<Vector2d>& touchdowns_P) {
  if (touchdowns_P.size() < kMinTouchdownsFor2Sigma) return std::nullopt;
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  for (const auto& p : touchdowns_P) M += p * p.transpose();
  M /= static_cast<double>(touchdowns_P.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(M);  // eigenvalues ascending
  const Vector2d axis = es.eigenvectors().col(1);
  double deg = std::atan2(axis.y(), axis.x()) * 180.0 / M_PI;
  if (deg < 0.0) deg += 180.0;
  if (deg >= 180.0) deg -= 180.0;
  return LandingEllipse{2.0 * std::sqrt(std::max(0.0, es.eigenvalues()(1))),
                        2.0 * std::sqrt(std::max(0.0, es.eigenvalues()(0))), deg};
}

}  // namespace aerie::runtime
