#include "aerie/guidance/sequencer.hpp"

#include "aerie/core/check.hpp"

namespace aerie::guidance {

uint64_t Sequencer::append(std::shared_ptr<const Trajectory> segment, ElementType type,
                           std::string label) {
  AERIE_CHECK(segment && !segment->empty() && type != ElementType::kVolatile,
              "append takes a non-empty, non-volatile segment");
  SequenceElement e;
  e.segment = std::move(segment);
  e.type = type;
  e.id = next_id_++;
  e.label = std::move(label);
  const bool was_idle = idle();
  list_.push_back(std::move(e));
  if (was_idle) current_ = std::prev(list_.end());  // starts at the next step
  return list_.back().id;
}

uint64_t Sequencer::insert_volatile(std::shared_ptr<const Trajectory> segment, Timestamp now,
                                    std::string label) {
  AERIE_CHECK(segment && !segment->empty(), "a volatile segment must not be empty");
  advance(now);
  SequenceElement e;
  e.segment = std::move(segment);
  e.type = ElementType::kVolatile;
  e.id = next_id_++;
  e.label = std::move(label);
  if (!idle()) {
    if (!current_->started) enter(current_, now);
    current_->paused_at = now;
  }
  const Iter it = list_.insert(current_, std::move(e));
  enter(it, now);
  current_ = it;
  return it->id;
}

void Sequencer::enter(Iter it, Timestamp start) {
  it->start = start;
  it->started = true;
}

void Sequencer::hold_at(const msgs::TrajectoryPoint& p) {
  msgs::TrajectoryPoint rest;
  rest.p_WB = p.p_WB;
  rest.yaw = p.yaw;
  hold_ = rest;
}

void Sequencer::abort_current(Timestamp now) {
  advance(now);
  if (idle()) return;
  hold_at(sample_current(now));
  if (current_->type == ElementType::kVolatile) {
    const Iter paused = list_.erase(current_);
    current_ = paused;
    if (!idle() && current_->paused_at) {
      current_->start += now - *current_->paused_at;
      current_->paused_at.reset();
    }
    return;
  }
  current_ = std::next(current_);
  if (!idle()) enter(current_, now);
}

void Sequencer::advance(Timestamp t) {
  while (!idle()) {
    SequenceElement& e = *current_;
    if (!e.started) enter(current_, t);
    const Duration length = Duration::seconds(e.segment->duration());
    const Timestamp end = e.start + length;
    if (t < end) return;
    switch (e.type) {
      case ElementType::kCyclic:
        // Rewind: the lap restarts where the previous one ended.
        e.start = end;
        break;
      case ElementType::kSingle:
        hold_at(e.segment->back());
        current_ = std::next(current_);
        if (!idle()) enter(current_, end);
        break;
      case ElementType::kVolatile: {
        hold_at(e.segment->back());
        current_ = list_.erase(current_);
        if (!idle() && current_->paused_at) {
          // Resume exactly where the paused element was left.
          current_->start += end - *current_->paused_at;
          current_->paused_at.reset();
        }
        break;
      }
    }
  }
}

msgs::TrajectoryPoint Sequencer::sample_current(Timestamp t) const {
  const SequenceElement& e = *current_;
  return e.segment->sample((t - e.start).seconds());
}

msgs::TrajectoryPoint Sequencer::step(Timestamp t) {
  advance(t);
  msgs::TrajectoryPoint p = idle() ? hold_.value_or(msgs::TrajectoryPoint{}) : sample_current(t);
  p.t = t;
  last_ = p;
  return p;
}

void Sequencer::prune() {
  list_.erase(list_.begin(), current_);
}

void Sequencer::clear() {
  hold_at(last_);
  list_.clear();
  current_ = list_.end();
}

const SequenceElement* Sequencer::current() const {
  return idle() ? nullptr : &*current_;
}

std::vector<uint64_t> Sequencer::ids() const {
  std::vector<uint64_t> out;
  for (const auto& e : list_) out.push_back(e.id);
  return out;
}

}  // namespace aerie::guidance
