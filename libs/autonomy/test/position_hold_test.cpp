// The position-hold test as scripted, time-stepped scenarios at the engine's
// 20 Hz: a wind the vehicle cannot fly against trips it, a gust that the
// vehicle recovers from does not, and nothing counts while no reference is
// being flown.

#include "aerie/autonomy/position_hold.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>

namespace {

using aerie::autonomy::PositionHoldMonitor;
using aerie::autonomy::PositionHoldParams;
using Eigen::Vector2d;

constexpr double kDt = 0.05;

// Steps the monitor with the estimate `est(t)` against a reference held at
// the origin; the time of the first trip, if any, within `duration_s`.
std::optional<double> first_trip(PositionHoldMonitor& m, double duration_s,
                                 const std::function<Vector2d(double)>& est,
                                 const std::function<bool(double)>& tracking = nullptr) {
  for (int k = 0; k * kDt <= duration_s; ++k) {
    const double t = k * kDt;
    if (m.update(kDt, Vector2d::Zero(), est(t), tracking ? tracking(t) : true)) return t;
  }
  return std::nullopt;
}

TEST(PositionHold, ADriftDownwindTripsOnceBeyondTheErrorForTheTime) {
  const PositionHoldParams p{4.0, 5.0, 0.5};
  PositionHoldMonitor m(p);
  // Blown away at 1 m/s: beyond 4 m at t = 4 s, so the trip comes at 9 s.
  const auto trip = first_trip(m, 60.0, [](double t) { return Vector2d(t, 0.0); });
  ASSERT_TRUE(trip);
  EXPECT_NEAR(*trip, 4.0 + p.time_s, 2 * kDt);
  EXPECT_GT(m.worst_m(), 8.9);
}

TEST(PositionHold, AVehicleThatFliesBackAfterAGustDoesNotTrip) {
  PositionHoldMonitor m({4.0, 5.0, 0.5});
  // Pushed 10 m out in 3 s, then back at 1 m/s: beyond 4 m for 8.3 s in
  // all, longer than time_s, but closing in on the reference from 3 s on.
  auto est = [](double t) {
    const double off = t < 3.0 ? 10.0 / 3.0 * t : std::max(0.0, 10.0 - (t - 3.0));
    return Vector2d(0.0, off);
  };
  EXPECT_FALSE(first_trip(m, 30.0, est));
}

// The fault matrix's gust (57 km/h for 4 s) as the vehicle flew it: blown
// off at up to 4.5 m/s, reversing at 3 m/s^2 once the gust ends, back at
// 5 m/s. The error is beyond 4 m for about 7 s and not closing for about
// 4.5 s of them: the default parameters ride it out.
TEST(PositionHold, TheFaultMatrixGustIsRiddenOut) {
  PositionHoldMonitor m(PositionHoldParams{});
  double off = 0.0, v = 0.0, last_t = 0.0;
  auto est = [&](double t) {
    const double dt = t - last_t;
    last_t = t;
    v = t < 4.0 ? std::min(4.5, 3.0 * t) : std::max(-5.0, v - 3.0 * dt);
    off = std::max(0.0, off + v * dt);
    return Vector2d(off, 0.0);
  };
  EXPECT_FALSE(first_trip(m, 30.0, est));
  EXPECT_GT(m.worst_m(), 14.0);
}

TEST(PositionHold, BlownFarOffItTripsWithoutWaitingTheTime) {
  const PositionHoldParams p;  // far_error_m 25 m
  // Blown away at 10 m/s (a 70 km/h wind): beyond 4 m at 0.4 s, beyond 25 m
  // at 2.5 s, well before time_s has passed.
  PositionHoldMonitor m(p);
  const auto trip = first_trip(m, 60.0, [](double t) { return Vector2d(10.0 * t, 0.0); });
  ASSERT_TRUE(trip);
  EXPECT_NEAR(*trip, p.far_error_m / 10.0, 2 * kDt);
  // Thrown that far but already flying back: no trip.
  PositionHoldMonitor back(p);
  EXPECT_FALSE(first_trip(back, 10.0, [](double t) { return Vector2d(30.0 - 2.0 * t, 0.0); }));
}

// The reference jumps 26 m (a new plan from elsewhere: the restarted
// engine's return) and the vehicle flies to it: not a drift, no trip.
TEST(PositionHold, AReferenceThatJumpsIsNotADrift) {
  PositionHoldMonitor m{PositionHoldParams{}};
  auto est = [](double t) {
    return t < 1.0 ? Vector2d(0.0, 0.0) : Vector2d(26.0 - std::min(26.0, 8.0 * (t - 1.0)), 0.0);
  };
  EXPECT_FALSE(first_trip(m, 10.0, est));
}

TEST(PositionHold, AStationaryOffsetBeyondTheErrorTrips) {
  // Held 5 m off, neither closing nor opening: a wind just at the limit.
  PositionHoldMonitor m({4.0, 5.0, 0.5});
  const auto trip = first_trip(m, 20.0, [](double) { return Vector2d(3.0, 4.0); });
  ASSERT_TRUE(trip);
  EXPECT_NEAR(*trip, 5.0, 2 * kDt);
}

TEST(PositionHold, NothingCountsWhileNoReferenceIsFlownAndRearmStartsOver) {
  PositionHoldMonitor m({4.0, 5.0, 0.5});
  auto far = [](double) { return Vector2d(10.0, 0.0); };
  // Not tracking for the first 20 s (on the ground, the emergency controller).
  const auto trip = first_trip(m, 40.0, far, [](double t) { return t >= 20.0; });
  ASSERT_TRUE(trip);
  EXPECT_NEAR(*trip, 25.0, 2 * kDt);
  PositionHoldMonitor n({4.0, 5.0, 0.5});
  EXPECT_FALSE(first_trip(n, 4.0, far));
  n.rearm();
  EXPECT_FALSE(first_trip(n, 4.0, far));  // 4 s again, not 8 s in a row
}

}  // namespace
