#pragma once
/// The trajectory sequencer (paper §5, figure of sequencing examples): a
/// doubly-linked list of elements, each holding a trajectory segment, a start
/// time and a type, that plays segments one after another and yields the
/// reference at the guidance rate (20 Hz in the paper).
///
///  - single:   played once, then `current` moves to the next element;
///  - cyclic:   rewound each time it ends; `current` never advances until the
///              cycle is aborted;
///  - volatile: inserted in front of `current` (e.g. a transfer that corrects a
///              large tracking error); the element it displaced is paused,
///              the volatile one is tracked, then removed, and the paused
///              element resumes from where it was paused.
///
/// When nothing is left to play the sequencer holds the last reference at rest.
/// Time is an argument: the sequencer never reads a clock.

#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/timestamp.hpp"
#include "aerie/guidance/trajectory.hpp"

namespace aerie::guidance {

enum class ElementType { kSingle, kCyclic, kVolatile };

struct SequenceElement {
  std::shared_ptr<const Trajectory> segment;
  Timestamp start;  ///< when the segment (or the current lap of a cyclic one) began
  ElementType type = ElementType::kSingle;
  uint64_t id = 0;
  std::string label;
  bool started = false;
  std::optional<Timestamp> paused_at;  ///< set while a volatile element displaces it
};

class Sequencer {
 public:
  /// Appends a single or cyclic element at the tail. It starts when its
  /// predecessor ends, or at the next `step` if the sequencer is idle. Returns
  /// its id. The segment must not be empty.
  uint64_t append(std::shared_ptr<const Trajectory> segment, ElementType type,
                  std::string label = "");

  /// Inserts a volatile element in front of the current one at `now`, pausing
  /// the current element. Returns its id.
  uint64_t insert_volatile(std::shared_ptr<const Trajectory> segment, Timestamp now,
                           std::string label = "");

  /// Ends the current element at `now` (a cyclic element's only way out); the
  /// next element starts at `now`. Aborting a volatile element resumes the
  /// element it paused. The caller keeps the reference continuous, typically by
  /// making the next element start from `reference(now)`.
  void abort_current(Timestamp now);

  /// Drops every element before `current` (played history).
  void prune();
  /// Removes every element; the last reference is held.
  void clear();

  /// Advances the list to time `t` (non-decreasing across calls) and returns
  /// the reference for `t`.
  msgs::TrajectoryPoint step(Timestamp t);

  /// The element being played, or null when idle.
  [[nodiscard]] const SequenceElement* current() const;
  /// True when nothing is left to play.
  [[nodiscard]] bool idle() const { return current_ == list_.end(); }
  /// Element ids in list order (for inspection and tests).
  [[nodiscard]] std::vector<uint64_t> ids() const;
  [[nodiscard]] size_t size() const { return list_.size(); }

 private:
  using Iter = std::list<SequenceElement>::iterator;
  void advance(Timestamp t);
  void enter(Iter it, Timestamp start);
  void hold_at(const msgs::TrajectoryPoint& p);
  [[nodiscard]] msgs::TrajectoryPoint sample_current(Timestamp t) const;

  std::list<SequenceElement> list_;
  Iter current_ = list_.end();
  uint64_t next_id_ = 1;
  std::optional<msgs::TrajectoryPoint> hold_;  // reference held while idle
  msgs::TrajectoryPoint last_;                 // last reference returned by step()
};

}  // namespace aerie::guidance
