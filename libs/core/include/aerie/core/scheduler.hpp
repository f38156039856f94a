#pragma once
/// A deterministic lockstep scheduler of rate groups (docs/architecture.md,
/// "Time": "rate groups are declared, not threaded"). Each task has a period and is run at every
/// multiple of it; tasks due at the same instant run in the order they were
/// added, so a run is a pure function of its inputs. A task may change its own
/// period (the simulator takes large steps while the vehicle rests) and may
/// wake another task early.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "aerie/core/timestamp.hpp"

namespace aerie {

class Scheduler {
 public:
  using Task = std::function<void(Timestamp)>;
  using TaskId = size_t;

  /// A scheduler whose clock starts at `start` (a run resumed from a
  /// checkpoint continues the clock it stopped at).
  explicit Scheduler(Timestamp start = Timestamp{}) : now_(start) {}

  /// Adds a task first due at `start` and then every `period` (> 0).
  TaskId add(std::string name, Duration period, Task task, Timestamp start);
  /// Adds a task first due now and then every `period` (> 0).
  TaskId add(std::string name, Duration period, Task task) {
    return add(std::move(name), period, std::move(task), now_);
  }

  /// Changes the period; the next run is one new period after the last one.
  void set_period(TaskId id, Duration period);
  /// Makes the task due at `at` (not earlier than now).
  void wake(TaskId id, Timestamp at);
  /// A disabled task is skipped until enabled again; it is then due at once.
  void set_enabled(TaskId id, bool enabled);

  /// Runs every task due up to and including `end`, in time order.
  void run_until(Timestamp end);
  /// Makes `run_until` return after the task that is running now.
  void request_stop() { stop_ = true; }
  [[nodiscard]] bool stopped() const { return stop_; }

  /// Time of the task running now (or of the last one run).
  [[nodiscard]] Timestamp now() const { return now_; }
  [[nodiscard]] Duration period(TaskId id) const { return tasks_[id].period; }
  [[nodiscard]] const std::string& name(TaskId id) const { return tasks_[id].name; }
  [[nodiscard]] uint64_t runs(TaskId id) const { return tasks_[id].runs; }

 private:
  struct Entry {
    std::string name;
    Duration period;
    Timestamp next;
    Timestamp last;
    Task fn;
    bool enabled = true;
    uint64_t runs = 0;
  };
  std::vector<Entry> tasks_;
  Timestamp now_;
  bool stop_ = false;
};

}  // namespace aerie
