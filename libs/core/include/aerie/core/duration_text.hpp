#pragma once
/// Durations as users write them: "90s", "15m", "4h", "1.5h", "250ms", or a
/// bare number of seconds.

#include <string>
#include <string_view>

#include "aerie/core/result.hpp"
#include "aerie/core/timestamp.hpp"

namespace aerie {

[[nodiscard]] Result<Duration> parse_duration(std::string_view text);
/// "1h 02m 03.5s" style.
[[nodiscard]] std::string format_duration(Duration d);

}  // namespace aerie
