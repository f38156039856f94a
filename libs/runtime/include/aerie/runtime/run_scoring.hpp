#pragma once
/// The truth-based scoring of a SITL run (`aerie sim`): where each flight
/// really came to rest, in the pad frame, whether that is on the charging
/// surface, and the run's tallies. It is the one place that reads the
/// simulator's truth; nothing in the loop does.
///
/// Flights are scored one at a time as they end, so a run's flights can be
/// written out as it goes. A flight continued by an engine restarted in the
/// air (a computer reset) is one flight: `merge` joins the two records.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autonomy/engine.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::runtime {

/// One flight with the truth added.
struct ScoredFlight {
  autonomy::FlightRecord engine;
  std::string outcome;  ///< pad, off_pad, emergency, crash, aborted
  Eigen::Vector2d touchdown_P = Eigen::Vector2d::Zero();  ///< B's rest position in the pad frame
  double error_m = 0.0;
  /// How far the GPS receiver was off horizontally at the touchdown (the
  /// simulator's drift): what the pad re-localisation had to correct.
  double gps_error_m = 0.0;
  bool has_touchdown = false;
  /// The farthest B got from the pad horizontally in the flight [m] (truth):
  /// a fly-away shows here.
  double max_distance_m = 0.0;
};

/// The run's counts and landing statistics.
struct RunTally {
  int landed_on_pad = 0, landed_off_pad = 0, emergency_landings = 0, crashes = 0;
  int searches = 0;
  /// None below kMinTouchdownsFor2Sigma touchdowns.
  std::optional<double> landing_error_2sigma_major_m, landing_error_2sigma_minor_m;
};

class RunScorer {
 public:
  explicit RunScorer(const sim::PadParams& pad) : pad_(pad) {}
  /// A scorer that continues the tally of a run resumed from a checkpoint.
  RunScorer(const sim::PadParams& pad, const RunTally& prior,
            std::vector<Eigen::Vector2d> prior_touchdowns_P)
      : pad_(pad), touchdowns_(std::move(prior_touchdowns_P)), tally_(prior) {}

  /// Flight `number` came down with B at `p_WB` (truth), the receiver
  /// `gps_error_m` off. Only a flight's first touchdown counts: a hop and
  /// re-landing on a pad that gave no current is not a new landing.
  void touchdown(int number, const Eigen::Vector3d& p_WB, double gps_error_m);
  /// Flight `number` has B at `p_WB` (truth) now.
  void track(int number, const Eigen::Vector3d& p_WB);
  /// The engine's record of a flight, scored against its truth; `crashed`
  /// when the run ended in a crash during it.
  [[nodiscard]] ScoredFlight score(const autonomy::FlightRecord& f, bool crashed) const;
  /// Counts a scored flight in the tally.
  void count(const ScoredFlight& f);
  /// The tally so far, with the 2-sigma ellipse of the touchdowns on the pad.
  [[nodiscard]] RunTally tally() const;
  /// The touchdowns counted so far, in the pad frame.
  [[nodiscard]] const std::vector<Eigen::Vector2d>& touchdowns_P() const { return touchdowns_; }

 private:
  struct Truth {
    Eigen::Vector2d touchdown_P;
    double gps_error_m;
  };
  sim::PadParams pad_;
  std::map<int, Truth> truth_;  // by flight number
  std::map<int, double> max_distance_m_;
  std::vector<Eigen::Vector2d> touchdowns_;
  RunTally tally_;
};

/// `later` continues `earlier` (same flight number) under a restarted
/// engine: the takeoff and mission the first engine saw, the rest from the second.
[[nodiscard]] autonomy::FlightRecord merge(const autonomy::FlightRecord& earlier,
                                           const autonomy::FlightRecord& later);

/// Fewer touchdowns than this give no 2-sigma ellipse: one point has no
/// spread, and none has no error.
inline constexpr size_t kMinTouchdownsFor2Sigma = 2;

/// The paper's 2-sigma landing ellipse (§8.1): the touchdown positions'
/// second-moment matrix about the landing point (so a bias counts), its axes
/// 2 sqrt of the eigenvalues.
struct LandingEllipse {
  double major_m = 0.0;
  double minor_m = 0.0;
  /// The major axis's direction in the pad frame, from P's x axis towards y,
  /// in [0, 180) degrees.
  double major_axis_deg = 0.0;
};

/// None below kMinTouchdownsFor2Sigma touchdowns.
[[nodiscard]] std::optional<LandingEllipse> landing_error_2sigma(
    const std::vector<Eigen::Vector2d>& touchdowns_P);

}  // namespace aerie::runtime
