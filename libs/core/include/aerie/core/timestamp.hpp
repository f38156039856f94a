#pragma once
/// Time as an argument (docs/architecture.md, "Time"): algorithms never read a clock, they take a
/// `Timestamp` or a `Duration`. Both are int64 nanoseconds so that the
/// simulator's lockstep arithmetic is exact and bit-reproducible.

#include <cmath>
#include <compare>
#include <cstdint>

#include "aerie/core/check.hpp"

namespace aerie {

/// A signed span of time in integer nanoseconds.
class Duration {
 public:
  constexpr Duration() = default;
  [[nodiscard]] static constexpr Duration nanoseconds(int64_t ns) { return Duration(ns); }
  [[nodiscard]] static constexpr Duration milliseconds(int64_t ms) {
    return Duration(ms * 1'000'000);
  }
  /// Rounds to the nearest nanosecond. `s` must be finite and within
  /// kMaxSeconds: beyond int64's range the conversion is undefined (an
  /// overflow had turned 2 600 000 h into 0 s). Callers check what they read.
  [[nodiscard]] static Duration seconds(double s) {
    AERIE_CHECK(std::abs(s) <= kMaxSeconds, "a duration beyond 290 years (or NaN)");
    return Duration(static_cast<int64_t>(std::llround(s * 1e9)));
  }
  /// About 290 years: int64 nanoseconds, with room to add two.
  static constexpr double kMaxSeconds = 4.6e9;
  /// The period of a rate in hertz, rounded to the nearest nanosecond.
  [[nodiscard]] static Duration period_of(double hz) { return seconds(1.0 / hz); }

  [[nodiscard]] constexpr int64_t ns() const { return ns_; }
  [[nodiscard]] constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const Duration&) const = default;
  constexpr Duration operator+(Duration o) const { return Duration(ns_ + o.ns_); }
  constexpr Duration operator-(Duration o) const { return Duration(ns_ - o.ns_); }
  constexpr Duration operator-() const { return Duration(-ns_); }
  constexpr Duration operator*(int64_t k) const { return Duration(ns_ * k); }
  constexpr Duration& operator+=(Duration o) {
    ns_ += o.ns_;
    return *this;
  }
  constexpr Duration& operator-=(Duration o) {
    ns_ -= o.ns_;
    return *this;
  }

 private:
  constexpr explicit Duration(int64_t ns) : ns_(ns) {}
  int64_t ns_ = 0;
};

/// A point in time: integer nanoseconds since the start of a run (SITL) or since
/// an arbitrary epoch fixed by the back end.
class Timestamp {
 public:
  constexpr Timestamp() = default;
  [[nodiscard]] static constexpr Timestamp from_ns(int64_t ns) { return Timestamp(ns); }
  [[nodiscard]] static Timestamp from_seconds(double s) {
    AERIE_CHECK(std::abs(s) <= Duration::kMaxSeconds, "a time beyond 290 years (or NaN)");
    return Timestamp(static_cast<int64_t>(std::llround(s * 1e9)));
  }

  [[nodiscard]] constexpr int64_t ns() const { return ns_; }
  [[nodiscard]] constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const Timestamp&) const = default;
  constexpr Timestamp operator+(Duration d) const { return Timestamp(ns_ + d.ns()); }
  constexpr Timestamp operator-(Duration d) const { return Timestamp(ns_ - d.ns()); }
  constexpr Duration operator-(Timestamp o) const { return Duration::nanoseconds(ns_ - o.ns_); }
  constexpr Timestamp& operator+=(Duration d) {
    ns_ += d.ns();
    return *this;
  }

 private:
  constexpr explicit Timestamp(int64_t ns) : ns_(ns) {}
  int64_t ns_ = 0;
};

}  // namespace aerie
