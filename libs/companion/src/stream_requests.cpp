#include "aerie/companion/stream_requests.hpp"

#include <cmath>
#include <cstdio>

namespace aerie::companion {

namespace ml = mavlink;

namespace {

constexpr auto kSetMessageInterval = static_cast<uint16_t>(ml::MavCmd::kSetMessageInterval);

const char* message_name(uint32_t id) {
  switch (id) {
    case ml::AttitudeQuaternion::kId:
      return "ATTITUDE_QUATERNION";
    case ml::LocalPositionNed::kId:
      return "LOCAL_POSITION_NED";
    case ml::HighresImu::kId:
      return "HIGHRES_IMU";
    case ml::BatteryStatus::kId:
      return "BATTERY_STATUS";
    case ml::ExtendedSysState::kId:
      return "EXTENDED_SYS_STATE";
  }
  return "message";
}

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
    char line[96];
    std::snprintf(line, sizeof line, "%s (%u) at %g Hz: %s", message_name(a.asked.message_id),
                  a.asked.message_id, a.asked.rate_hz,
                  a.state == ml::CommandState::kTimedOut ? "no answer" : ml::to_string(a.result));
    if (!out.empty()) out += "; ";
    out += line;
  }
  return out;
}

}  // namespace aerie::companion
