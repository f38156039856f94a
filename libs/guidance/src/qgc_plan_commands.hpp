#pragma once
// Internal to the plan import: the MAVLink mission commands (common.xml,
// MAV_CMD) named in messages, and for those aerie does not convert, what the
// operator should change.

#include <string>

namespace aerie::guidance::detail {

enum class PlanCommand : int {
  kNavWaypoint = 16,
  kNavLoiterTime = 19,
  kNavReturnToLaunch = 20,
  kNavLand = 21,
  kNavTakeoff = 22,
  kDoJump = 177,
  kDoChangeSpeed = 178,
};

// "NAV_WAYPOINT", or "" for a command this table does not know.
[[nodiscard]] const char* command_name(int command);

// Why aerie refuses `command`, and what to change (one clause, no full stop).
[[nodiscard]] std::string refusal(int command);

}  // namespace aerie::guidance::detail
