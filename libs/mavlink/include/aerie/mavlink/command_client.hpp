#pragma once
/// The sender's side of MAVLink's command protocol (mavlink.io, "Command
/// Protocol"): a COMMAND_LONG is sent until a COMMAND_ACK for the same
/// command comes back. Without an answer it is sent again after `retry_s`,
/// its `confirmation` field counting the resends, at most `max_attempts`
/// times in all; then it has timed out. MAV_RESULT_IN_PROGRESS stops the
/// resending and waits up to `in_progress_timeout_s` for the final answer.
/// One command of each id is in flight at a time, as the protocol asks.
///
/// A pure class: time is passed in and nothing is sent here; the caller
/// sends what `due` returns and hands over every COMMAND_ACK it reads.

#include <map>
#include <optional>
#include <vector>

#include "aerie/core/timestamp.hpp"
#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/commands.hpp"
#include "aerie/mavlink/messages.hpp"

namespace aerie::mavlink {

struct CommandClientParams {
  friend bool operator==(const CommandClientParams&, const CommandClientParams&) = default;
  double retry_s = 1.0;  ///< no answer this long: sent again
  int max_attempts = 3;  ///< sends in all before it has timed out
  double in_progress_timeout_s = 10.0;
};

enum class CommandState { kPending, kInProgress, kAccepted, kRefused, kTimedOut };
[[nodiscard]] const char* to_string(CommandState s);

struct CommandStatus {
  CommandState state = CommandState::kPending;
  MavResult result = MavResult::kAccepted;  ///< the answer, once there is one
  int attempts = 0;                         ///< sends so far
  Timestamp submitted;
};

class CommandClient {
 public:
  /// `self`: who we are (acks addressed elsewhere are not ours).
  CommandClient(CommandClientParams p, Endpoint self) : p_(p), self_(self) {}

  /// Queues `c` to be sent at the next `due`. False: a command with the same
  /// id is still in flight (submit it again once that one has an answer).
  [[nodiscard]] bool submit(Timestamp now, const CommandLong& c);
  /// A COMMAND_ACK read from `from`.
  void on_ack(Timestamp now, const CommandAck& a, Endpoint from);
  /// What to send now: first sends and resends, `confirmation` set.
  [[nodiscard]] std::vector<CommandLong> due(Timestamp now);
  /// The latest state of the command with id `command` (none: never submitted).
  [[nodiscard]] std::optional<CommandStatus> status(uint16_t command) const;
  /// True while a command with that id waits for its answer.
  [[nodiscard]] bool in_flight(uint16_t command) const;

 private:
  struct Entry {
    CommandLong message;
    CommandStatus status;
    Timestamp next_send, deadline;
  };
  CommandClientParams p_;
  Endpoint self_;
  std::map<uint16_t, Entry> entries_;
};

}  // namespace aerie::mavlink
