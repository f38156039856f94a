#pragma once
/// Durations as users write them: "90s", "15m", "4h", "1.5h", "250ms", or a
/// bare number of seconds.

#include <string>
#include <string_view>

#include "aerie/core/result.hpp"
#include "aerie/core/timestamp.hpp"

namespace aerie {

/// The longest run, and so the latest time anything in a run can happen:
/// ten years, far beyond any study and well inside int64 nanoseconds.
inline constexpr double kMaxRunSeconds = 10.0 * 365.25 * 86400.0;

/// At most kMaxRunSeconds.
[[nodiscard]] Result<Duration> parse_duration(std::string_view text);
/// "1h 02m 03.5s" style.
[[nodiscard]] std::string format_duration(Duration d);

}  // namespace aerie
