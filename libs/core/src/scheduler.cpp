#include "aerie/core/scheduler.hpp"

#include "aerie/core/check.hpp"

namespace aerie {

Scheduler::TaskId Scheduler::add(std::string name, Duration period, Task task, Timestamp start) {
  AERIE_CHECK(period > Duration{}, "a task's period must be positive (zero would run it forever)");
  tasks_.push_back(Entry{std::move(name), period, start, start, std::move(task), true, 0});
  return tasks_.size() - 1;
}

void Scheduler::set_period(TaskId id, Duration period) {
  AERIE_CHECK(period > Duration{}, "a task's period must be positive (zero would run it forever)");
  AERIE_CHECK(id < tasks_.size(), "no task with this id");
  Entry& e = tasks_[id];
  e.period = period;
  e.next = e.runs == 0 ? e.next : e.last + period;
  if (e.next < now_) e.next = now_;
}

void Scheduler::wake(TaskId id, Timestamp at) {
  AERIE_CHECK(id < tasks_.size(), "no task with this id");
  Entry& e = tasks_[id];
  e.next = at < now_ ? now_ : at;
}

void Scheduler::set_enabled(TaskId id, bool enabled) {
  AERIE_CHECK(id < tasks_.size(), "no task with this id");
  Entry& e = tasks_[id];
  if (enabled && !e.enabled) e.next = now_;
  e.enabled = enabled;
}

void Scheduler::run_until(Timestamp end) {
  stop_ = false;
  while (!stop_) {
    Entry* due = nullptr;
    for (Entry& e : tasks_) {
      if (e.enabled && (due == nullptr || e.next < due->next)) due = &e;
    }
    if (due == nullptr || due->next > end) break;
    now_ = due->next;
    due->last = now_;
    due->next = now_ + due->period;
    ++due->runs;
    due->fn(now_);
  }
}

}  // namespace aerie
