#include "aerie/guidance/polynomial.hpp"

#include "aerie/core/check.hpp"

namespace aerie::guidance {
namespace {

// In normalised time s in [0, 1], the start constraints give a_0..a_4 directly
// (a_r = x^(r)(0) / r!). The end constraints are then a 5x5 linear system
//   sum_{k=5..9} k!/(k-r)! a_k = x^(r)(1) - sum_{k<5} k!/(k-r)! a_k,  r = 0..4,
// whose matrix depends on nothing else. This is its exact inverse (computed in
// rational arithmetic; any wrong entry breaks the end-constraint tests), so the
// solve is closed form.
constexpr double kEndInverse[5][5] = {
    {126.0, -56.0, 21.0 / 2.0, -1.0, 1.0 / 24.0},
    {-420.0, 196.0, -77.0 / 2.0, 23.0 / 6.0, -1.0 / 6.0},
    {540.0, -260.0, 53.0, -11.0 / 2.0, 1.0 / 4.0},
    {-315.0, 155.0, -65.0 / 2.0, 7.0 / 2.0, -1.0 / 6.0},
    {70.0, -35.0, 15.0 / 2.0, -5.0 / 6.0, 1.0 / 24.0},
};

// falling[r][k] = k! / (k - r)! for k >= r (the r-th derivative factor of s^k).
constexpr std::array<std::array<double, 10>, 5> make_falling() {
  std::array<std::array<double, 10>, 5> f{};
  for (int r = 0; r < 5; ++r) {
    for (int k = r; k < 10; ++k) {
      double v = 1.0;
      for (int i = 0; i < r; ++i) v *= k - i;
      f[r][k] = v;
    }
  }
  return f;
}
constexpr auto kFalling = make_falling();
constexpr double kFactorial[5] = {1.0, 1.0, 2.0, 6.0, 24.0};

// Coefficients in normalised time of the polynomial that starts with
// derivatives `s0` and ends with `s1` (both already with respect to normalised
// time): a_r = s0_r / r! for r < 5, then the closed-form end solve.
std::array<double, 10> solve_normalized(const Derivatives& s0, const Derivatives& s1) {
  std::array<double, 10> a{};
  for (int r = 0; r < 5; ++r) a[r] = s0[r] / kFactorial[r];
  double rhs[5];
  for (int r = 0; r < 5; ++r) {
    double known = 0.0;
    for (int k = r; k < 5; ++k) known += kFalling[r][k] * a[k];
    rhs[r] = s1[r] - known;
  }
  for (int i = 0; i < 5; ++i) {
    double acc = 0.0;
    for (int r = 0; r < 5; ++r) acc += kEndInverse[i][r] * rhs[r];
    a[5 + i] = acc;
  }
  return a;
}

// Derivatives 0..4 of sum c_k x^k at x, times scale^r.
Derivatives horner(const std::array<double, 10>& c, double x, double scale_step) {
  Derivatives out{};
  double scale = 1.0;
  for (int r = 0; r < 5; ++r) {
    double acc = 0.0;
    for (int k = 9; k >= r; --k) acc = acc * x + kFalling[r][k] * c[k];
    out[r] = acc * scale;
    scale *= scale_step;
  }
  return out;
}

}  // namespace

Polynomial9 Polynomial9::fully_constrained(const Derivatives& start, const Derivatives& end,
                                           double T) {
  AERIE_CHECK(T > 0.0, "a polynomial's duration must be positive");
  Polynomial9 p;
  p.duration_ = T;
  p.inv_duration_ = 1.0 / T;
  // Derivatives with respect to s = t / T are T^r times those in t; with
  // respect to sigma = 1 - s they also flip sign with every order.
  double Tr = 1.0;
  Derivatives s0{}, s1{}, r0{}, r1{};
  for (int r = 0; r < 5; ++r) {
    const double sign = (r % 2 == 0) ? 1.0 : -1.0;
    s0[r] = start[r] * Tr;
    s1[r] = end[r] * Tr;
    r0[r] = sign * s1[r];
    r1[r] = sign * s0[r];
    Tr *= T;
  }
  p.a_ = solve_normalized(s0, s1);
  p.b_ = solve_normalized(r0, r1);
  return p;
}

Polynomial9 Polynomial9::linear(double x0, double v, double T) {
  AERIE_CHECK(T > 0.0, "a polynomial's duration must be positive");
  Polynomial9 p;
  p.duration_ = T;
  p.inv_duration_ = 1.0 / T;
  p.a_[0] = x0;
  p.a_[1] = v * T;
  p.b_[0] = x0 + v * T;
  p.b_[1] = -v * T;
  return p;
}

Derivatives Polynomial9::evaluate(double t) const {
  if (2.0 * t <= duration_) return horner(a_, t * inv_duration_, inv_duration_);
  // d/dt = -(1/T) d/dsigma
  return horner(b_, (duration_ - t) * inv_duration_, -inv_duration_);
}

double Polynomial9::value(double t) const {
  const bool first_half = 2.0 * t <= duration_;
  const auto& c = first_half ? a_ : b_;
  const double x = first_half ? t * inv_duration_ : (duration_ - t) * inv_duration_;
  double acc = 0.0;
  for (int k = 9; k >= 0; --k) acc = acc * x + c[k];
  return acc;
}

}  // namespace aerie::guidance
