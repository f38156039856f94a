#include "aerie/companion/stream_requests.hpp"

#include <cmath>
#include <cstdio>

#include "aerie/mavlink/codec.hpp"

namespace aerie::companion {

namespace ml = mavlink;

namespace {

constexpr auto kSetMessageInterval = static_cast<uint16_t>(ml::MavCmd::kSetMessageInterval);

}  // namespace

StreamRequests::StreamRequests(std::vector<StreamRate> rates, ml::CommandClientParams p,
                               ml::Endpoint self, ml::Endpoint autopilot)
    : rates_(std::move(rates)), autopilot_(autopilot), commands_(p, self) {}

std::vector<ml::CommandLong> StreamRequests::step(Timestamp now) {
  if (in_flight_) {
    const auto s = commands_.status(kSetMessageInterval);
    if (s && s->state != ml::CommandState::kPending && s->state != ml::CommandState::kInProgress) {
      answers_.push_back({rates_[next_ - 1], s->state, s->result});
      in_flight_ = false;
    }
  }
  if (!in_flight_ && next_ < rates_.size()) {
    const StreamRate& r = rates_[next_++];
    ml::CommandLong c;
    c.target_system = autopilot_.system_id;
    c.target_component = autopilot_.component_id;
    c.command = kSetMessageInterval;
    c.param1 = static_cast<float>(r.message_id);
    c.param2 = static_cast<float>(std::round(1e6 / r.rate_hz));
    in_flight_ = commands_.submit(now, c);
  }
  return commands_.due(now);
}

std::string StreamRequests::refusals() const {
  std::string out;
  for (const StreamAnswer& a : answers_) {
    if (a.state == ml::CommandState::kAccepted) continue;
    const ml::MessageInfo* info = ml::find_message(a.asked.message_id);
    const std::string name = info ? std::string(info->name) : "message";
    char line[128];
    std::snprintf(line, sizeof line, "%s (%u) at %g Hz: %s", name.c_str(), a.asked.message_id,
                  a.asked.rate_hz,
                  a.state == ml::CommandState::kTimedOut ? "no answer" : ml::to_string(a.result));
    if (!out.empty()) out += "; ";
    out += line;
  }
  return out;
}

}  // namespace aerie::companion
