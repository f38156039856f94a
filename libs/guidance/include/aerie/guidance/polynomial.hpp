#pragma once
/// The 9th-order polynomial that is the building block of all guidance (paper
/// §5): ten coefficients are fixed in closed form by position, velocity,
/// acceleration, jerk and snap at both ends of a duration T, so that a chain of
/// such pieces is smooth up to snap and needs no online optimisation.

#include <array>

namespace aerie::guidance {

/// Derivatives 0..4 of one scalar channel: value, 1st (velocity), 2nd, 3rd, 4th (snap).
using Derivatives = std::array<double, 5>;

class Polynomial9 {
 public:
  /// The zero polynomial over [0, 1] s.
  Polynomial9() = default;

  /// The unique 9th-order polynomial over [0, T] that meets `start` at 0 and
  /// `end` at T (all derivatives up to snap). Requires T > 0.
  [[nodiscard]] static Polynomial9 fully_constrained(const Derivatives& start,
                                                     const Derivatives& end, double T);
  /// x(t) = x0 + v t over [0, T] (constant velocity; a constant when v = 0).
  [[nodiscard]] static Polynomial9 linear(double x0, double v, double T);

  /// The same polynomial plus a constant.
  [[nodiscard]] Polynomial9 offset(double c) const {
    Polynomial9 p = *this;
    p.a_[0] += c;
    p.b_[0] += c;
    return p;
  }

  /// Derivatives 0..4 at time t in [0, T] [s] (extrapolates outside).
  [[nodiscard]] Derivatives evaluate(double t) const;
  /// Value only, at time t.
  [[nodiscard]] double value(double t) const;

  [[nodiscard]] double duration() const { return duration_; }

 private:
  // The polynomial is stored twice: expanded about the start (a_, in s = t/T)
  // and about the end (b_, in sigma = 1 - s), and each half is evaluated with
  // the expansion of its own end. In either expansion the first five
  // coefficients are the end constraints themselves, so the constraints hold to
  // rounding of the given values even when long durations make the monomial
  // coefficients large (snap * T^4), and joints between pieces stay exact.
  std::array<double, 10> a_{};
  std::array<double, 10> b_{};
  double duration_ = 1.0;
  double inv_duration_ = 1.0;
};

}  // namespace aerie::guidance
