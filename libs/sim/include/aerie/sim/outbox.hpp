#pragma once
/// Sensor output in flight: samples wait here until their delivery time
/// (sample time + latency), then the stack takes them, oldest first.

#include <deque>
#include <utility>
#include <vector>

#include "aerie/core/timestamp.hpp"

namespace aerie::sim {

template <class T>
class Outbox {
 public:
  void push(Timestamp deliver_at, T sample) { queue_.emplace_back(deliver_at, std::move(sample)); }

  /// Every sample due by `now`.
  [[nodiscard]] std::vector<T> take(Timestamp now) {
    std::vector<T> out;
    while (!queue_.empty() && queue_.front().first <= now) {
      out.push_back(std::move(queue_.front().second));
      queue_.pop_front();
    }
    return out;
  }
  [[nodiscard]] size_t pending() const { return queue_.size(); }
  void clear() { queue_.clear(); }

 private:
  std::deque<std::pair<Timestamp, T>> queue_;
};

}  // namespace aerie::sim
