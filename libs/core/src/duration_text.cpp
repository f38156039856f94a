#include "aerie/core/duration_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace aerie {

Result<Duration> parse_duration(std::string_view text) {
  const std::string shown(text);
  const auto bad = [&] {
    return Error{"'" + shown + "' is not a duration (expected e.g. 90s, 15m, 4h or 250ms)"};
  };
  if (text.empty()) return bad();
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin || !std::isfinite(value) || value < 0.0) return bad();
  const std::string_view unit(ptr, static_cast<size_t>(end - ptr));
  double scale = 0.0;
  if (unit.empty() || unit == "s")
    scale = 1.0;
  else if (unit == "ms")
    scale = 1e-3;
  else if (unit == "m" || unit == "min")
    scale = 60.0;
  else if (unit == "h")
    scale = 3600.0;
  else if (unit == "d")
    scale = 86400.0;
  else
    return bad();
  if (value * scale > kMaxRunSeconds) {
    return Error{"'" + shown + "' is longer than the longest run (10 years, 3652d)"};
  }
  return Duration::seconds(value * scale);
}

std::string format_duration(Duration d) {
  double s = d.seconds();
  const int h = static_cast<int>(s / 3600.0);
  s -= 3600.0 * h;
  const int m = static_cast<int>(s / 60.0);
  s -= 60.0 * m;
  char buf[64];
  if (h > 0)
    std::snprintf(buf, sizeof buf, "%dh %02dm %04.1fs", h, m, s);
  else if (m > 0)
    std::snprintf(buf, sizeof buf, "%dm %04.1fs", m, s);
  else
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

}  // namespace aerie
