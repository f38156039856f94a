#include "aerie/core/scheduler.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aerie/core/check.hpp"

namespace {

using aerie::Duration;
using aerie::InvariantViolation;
using aerie::Scheduler;
using aerie::Timestamp;

TEST(Scheduler, RunsRateGroupsInTimeOrderWithTiesInRegistrationOrder) {
  Scheduler s;
  using Entry = std::pair<char, int64_t>;  // task, time [ms]
  std::vector<Entry> log;
  s.add("fast", Duration::milliseconds(5),
        [&](Timestamp t) { log.emplace_back('F', t.ns() / 1'000'000); });
  s.add("slow", Duration::milliseconds(10),
        [&](Timestamp t) { log.emplace_back('S', t.ns() / 1'000'000); });
  s.run_until(Timestamp::from_ns(20'000'000));
  EXPECT_EQ(
      log,
      (std::vector<Entry>{
          {'F', 0}, {'S', 0}, {'F', 5}, {'F', 10}, {'S', 10}, {'F', 15}, {'F', 20}, {'S', 20}}));
}

TEST(Scheduler, PeriodChangesWakeAndDisable) {
  Scheduler s;
  int fast_runs = 0;
  Scheduler::TaskId physics = 0;
  physics = s.add("physics", Duration::milliseconds(1), [&](Timestamp t) {
    ++fast_runs;
    if (t == Timestamp::from_ns(9'000'000)) s.set_period(physics, Duration::seconds(1.0));
  });
  s.run_until(Timestamp::from_seconds(3.0));
  EXPECT_EQ(fast_runs, 10 + 2);  // 0..9 ms, then 1.009 s and 2.009 s
  s.set_period(physics, Duration::milliseconds(100));
  s.wake(physics, Timestamp::from_seconds(3.5));
  s.run_until(Timestamp::from_seconds(3.55));
  EXPECT_EQ(s.runs(physics), 13u);  // woken at 3.5 s
  s.set_enabled(physics, false);
  s.run_until(Timestamp::from_seconds(10.0));
  EXPECT_EQ(s.runs(physics), 13u);
}

TEST(Scheduler, StopRequestEndsTheRun) {
  Scheduler s;
  int n = 0;
  s.add("t", Duration::milliseconds(1), [&](Timestamp) {
    if (++n == 5) s.request_stop();
  });
  s.run_until(Timestamp::from_seconds(1.0));
  EXPECT_EQ(n, 5);
  EXPECT_EQ(s.now(), Timestamp::from_ns(4'000'000));
}

// A resumed run's clock goes on from where it stopped: tasks added without a
// start are first due then, never at zero.
TEST(Scheduler, AClockStartedLaterRunsTasksFromItsStart) {
  const Timestamp start = Timestamp::from_seconds(3600.0);
  Scheduler s(start);
  std::vector<double> at;
  s.add("a", Duration::seconds(1.0), [&](Timestamp t) { at.push_back(t.seconds()); });
  s.run_until(start + Duration::seconds(2.0));
  EXPECT_EQ(at, (std::vector<double>{3600.0, 3601.0, 3602.0}));
  EXPECT_EQ(s.now(), start + Duration::seconds(2.0));
}

// A zero period would run the task forever at one instant. An assert
// guarded it, so a Release build hung; the check holds in every build.
TEST(Scheduler, AZeroPeriodIsRefusedInEveryBuild) {
  Scheduler s;
  EXPECT_THROW(s.add("stuck", Duration{}, [](Timestamp) {}), InvariantViolation);
  const auto id = s.add("ok", Duration::milliseconds(5), [](Timestamp) {});
  EXPECT_THROW(s.set_period(id, Duration::milliseconds(-1)), InvariantViolation);
  EXPECT_THROW(s.wake(id + 1, Timestamp{}), InvariantViolation);
  try {
    s.add("stuck", Duration{}, [](Timestamp) {});
  } catch (const InvariantViolation& e) {
    EXPECT_EQ(std::string(e.what()).rfind("invariant violated at scheduler.cpp:", 0), 0u)
        << e.what();
  }
}

}  // namespace
