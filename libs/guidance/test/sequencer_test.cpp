#include "aerie/guidance/sequencer.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "aerie/guidance/transfer.hpp"

namespace g = aerie::guidance;
using aerie::Duration;
using aerie::Timestamp;
using aerie::msgs::TrajectoryPoint;
using Eigen::Vector3d;

namespace {

TrajectoryPoint at(double x, double y = 0.0) {
  TrajectoryPoint p;
  p.p_WB = Vector3d(x, y, 5.0);
  return p;
}

// A rest-to-rest transfer of `T` seconds.
std::shared_ptr<const g::Trajectory> segment(const TrajectoryPoint& a, const TrajectoryPoint& b,
                                             double T) {
  return std::make_shared<const g::Trajectory>(g::make_transfer(a, b, T));
}

Timestamp sec(double s) {
  return Timestamp::from_seconds(s);
}

// Paper figure "sequence example 2": played forward into a cyclic element,
// which is rewound each time it ends (current never advances) until it is
// aborted and the list moves on.
// Cleared in the middle of a move: stepped on, the reference is the point
// reached, at rest.
TEST(Sequencer, ClearedMidMoveItHoldsThePointReachedAtRest) {
  g::Sequencer seq;
  (void)seq.append(segment(at(0), at(10), 4.0), g::ElementType::kSingle, "move");
  (void)seq.step(sec(0.0));
  const TrajectoryPoint mid = seq.step(sec(2.0));
  ASSERT_GT(mid.v_WB.norm(), 1.0);
  seq.clear();
  const TrajectoryPoint held = seq.step(sec(10.0));
  EXPECT_EQ(held.p_WB, mid.p_WB);
  EXPECT_EQ(held.v_WB, Vector3d::Zero());
  EXPECT_EQ(held.a_WB, Vector3d::Zero());
  EXPECT_EQ(held.extrapolated(5.0).p_WB, mid.p_WB);
}

TEST(Sequencer, CyclicRewindThenAbort) {
  g::Sequencer seq;
  const auto A = segment(at(0), at(10), 4.0);   // single
  const auto B = segment(at(10), at(10), 2.0);  // cyclic (a lap that returns to its start)
  const auto C = segment(at(10), at(20), 4.0);  // single
  const uint64_t a = seq.append(A, g::ElementType::kSingle, "A");
  const uint64_t b = seq.append(B, g::ElementType::kCyclic, "B");
  const uint64_t c = seq.append(C, g::ElementType::kSingle, "C");

  const Duration dt = Duration::period_of(20.0);
  Timestamp t = sec(0.0);
  // (1) -> (2): A plays, then B is entered at exactly t = 4 s.
  for (; t < sec(4.0); t += dt) {
    seq.step(t);
    ASSERT_EQ(seq.current()->id, a);
  }
  seq.step(t);
  ASSERT_EQ(seq.current()->id, b);
  EXPECT_EQ(seq.current()->start, sec(4.0));
  // (2) -> (4): ten laps of B; every time it finishes it is rewound.
  for (int lap = 0; lap < 10; ++lap) {
    for (int k = 0; k < 40; ++k, t += dt) {
      const TrajectoryPoint p = seq.step(t);
      ASSERT_EQ(seq.current()->id, b);
      ASSERT_EQ(seq.current()->start, sec(4.0 + 2.0 * lap));
      ASSERT_NEAR(p.p_WB.x(), 10.0, 1e-9);
    }
  }
  EXPECT_EQ(seq.ids(), (std::vector<uint64_t>{a, b, c}));
  // (5): the cycle is aborted; C starts at the abort time.
  const Timestamp abort_t = t + Duration::milliseconds(20);
  seq.abort_current(abort_t);
  ASSERT_EQ(seq.current()->id, c);
  EXPECT_EQ(seq.current()->start, abort_t);
  const TrajectoryPoint mid = seq.step(abort_t + Duration::seconds(2.0));
  EXPECT_NEAR(mid.p_WB.x(), 15.0, 1e-9);
  // After C ends the sequencer holds its end at rest.
  const TrajectoryPoint end = seq.step(abort_t + Duration::seconds(10.0));
  EXPECT_TRUE(seq.idle());
  EXPECT_NEAR(end.p_WB.x(), 20.0, 1e-9);
  EXPECT_EQ(end.v_WB.norm(), 0.0);
}

// Paper figure "sequence example 3": a volatile element is inserted in front of
// current, pausing it; once it is finished it is removed and the original
// element resumes where it was paused.
TEST(Sequencer, VolatileInsertPauseRemovalResume) {
  g::Sequencer seq;
  const auto A = segment(at(0), at(10), 10.0);
  const auto B = segment(at(10), at(10, 10), 10.0);
  const uint64_t a = seq.append(A, g::ElementType::kSingle, "A");
  const uint64_t b = seq.append(B, g::ElementType::kSingle, "B");
  const Duration dt = Duration::period_of(20.0);

  Timestamp t = sec(0.0);
  for (; t < sec(3.0); t += dt) seq.step(t);
  // (1): at t = 3 s the vehicle is far off the reference; a correcting transfer
  // from where it is back to the paused reference point is inserted.
  const TrajectoryPoint paused_ref = seq.step(t);
  const double progress_at_pause = paused_ref.p_WB.x();
  const auto V = segment(at(progress_at_pause, 3.0), paused_ref, 2.0);
  const uint64_t v = seq.insert_volatile(V, t, "V");
  EXPECT_EQ(seq.ids(), (std::vector<uint64_t>{v, a, b}));
  EXPECT_EQ(seq.current()->id, v);
  // (2): V is tracked; A stays paused.
  const Timestamp inserted = t;
  for (t += dt; t < inserted + Duration::seconds(2.0); t += dt) {
    const TrajectoryPoint p = seq.step(t);
    ASSERT_EQ(seq.current()->id, v);
    ASSERT_GT(p.p_WB.y(), -1e-9);
  }
  // (3): V finished: removed, A is current again and resumes at the pause point.
  const TrajectoryPoint resumed = seq.step(inserted + Duration::seconds(2.0));
  EXPECT_EQ(seq.current()->id, a);
  EXPECT_EQ(seq.ids(), (std::vector<uint64_t>{a, b}));
  EXPECT_NEAR(resumed.p_WB.x(), progress_at_pause, 1e-9);
  EXPECT_NEAR(resumed.p_WB.y(), 0.0, 1e-9);
  // (4): evaluation continues; A now ends 2 s later than planned and B follows.
  EXPECT_EQ(seq.current()->start, sec(2.0));
  seq.step(sec(11.9));
  EXPECT_EQ(seq.current()->id, a);
  seq.step(sec(12.0));
  EXPECT_EQ(seq.current()->id, b);
  EXPECT_EQ(seq.current()->start, sec(12.0));
}

TEST(Sequencer, AppendWhileIdleStartsAtNextStepAndPruneDropsHistory) {
  g::Sequencer seq;
  TrajectoryPoint p = seq.step(sec(1.0));
  EXPECT_TRUE(seq.idle());
  EXPECT_EQ(p.p_WB.norm(), 0.0);
  seq.append(segment(at(0), at(4), 2.0), g::ElementType::kSingle);
  seq.step(sec(5.0));
  EXPECT_EQ(seq.current()->start, sec(5.0));
  seq.append(segment(at(4), at(8), 2.0), g::ElementType::kSingle);
  seq.step(sec(7.5));
  EXPECT_EQ(seq.size(), 2u);
  seq.prune();
  EXPECT_EQ(seq.size(), 1u);
  p = seq.step(sec(20.0));
  EXPECT_TRUE(seq.idle());
  EXPECT_NEAR(p.p_WB.x(), 8.0, 1e-9);
  EXPECT_EQ(p.t, sec(20.0));
}

}  // namespace
