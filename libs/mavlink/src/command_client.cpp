#include "aerie/mavlink/command_client.hpp"

#include <algorithm>

namespace aerie::mavlink {

const char* to_string(CommandState s) {
  switch (s) {
    case CommandState::kPending:
      return "pending";
    case CommandState::kInProgress:
      return "in progress";
    case CommandState::kAccepted:
      return "accepted";
    case CommandState::kRefused:
      return "refused";
    case CommandState::kTimedOut:
      return "timed out";
  }
  return "?";
}

bool CommandClient::in_flight(uint16_t command) const {
  const auto it = entries_.find(command);
  return it != entries_.end() && (it->second.status.state == CommandState::kPending ||
                                  it->second.status.state == CommandState::kInProgress);
}

bool CommandClient::submit(Timestamp now, const CommandLong& c) {
  if (in_flight(c.command)) return false;
  Entry e;
  e.message = c;
  e.message.confirmation = 0;
  e.status.submitted = now;
  e.next_send = now;
  entries_[c.command] = e;
  return true;
}

void CommandClient::on_ack(Timestamp now, const CommandAck& a, Endpoint from) {
  const auto it = entries_.find(a.command);
  if (it == entries_.end()) return;
  Entry& e = it->second;
  // Only the target's answer, addressed to us (0: to everyone, as MAVLink 1 acks).
  const bool from_target =
      from.system_id == e.message.target_system &&
      (e.message.target_component == 0 || from.component_id == e.message.target_component);
  const bool to_us = (a.target_system == 0 || a.target_system == self_.system_id) &&
                     (a.target_component == 0 || a.target_component == self_.component_id);
  if (!from_target || !to_us || !in_flight(a.command)) return;
  e.status.result = static_cast<MavResult>(a.result);
  switch (e.status.result) {
    case MavResult::kAccepted:
      e.status.state = CommandState::kAccepted;
      return;
    case MavResult::kInProgress:
      e.status.state = CommandState::kInProgress;
      e.deadline = now + Duration::seconds(p_.in_progress_timeout_s);
      return;
    case MavResult::kTemporarilyRejected:
    case MavResult::kDenied:
    case MavResult::kUnsupported:
    case MavResult::kFailed:
      e.status.state = CommandState::kRefused;
      return;
  }
  e.status.state = CommandState::kRefused;  // a result MAV_RESULT does not name
  e.status.result = MavResult::kFailed;
}

std::vector<CommandLong> CommandClient::due(Timestamp now) {
  std::vector<CommandLong> out;
  for (auto& [id, e] : entries_) {
    if (e.status.state == CommandState::kInProgress && now >= e.deadline)
      e.status.state = CommandState::kTimedOut;
    if (e.status.state != CommandState::kPending || now < e.next_send) continue;
    if (e.status.attempts >= p_.max_attempts) {
      e.status.state = CommandState::kTimedOut;
      continue;
    }
    e.message.confirmation = static_cast<uint8_t>(std::min(e.status.attempts, 255));
    ++e.status.attempts;
    e.next_send = now + Duration::seconds(p_.retry_s);
    out.push_back(e.message);
  }
  return out;
}

std::optional<CommandStatus> CommandClient::status(uint16_t command) const {
  const auto it = entries_.find(command);
  if (it == entries_.end()) return std::nullopt;
  return it->second.status;
}

}  // namespace aerie::mavlink
