// Forward-mode automatic differentiation with two directions, for the partial derivatives
// of a term's contribution (model.hpp differentiates a term's value() through it when the
// term declares no partials). A dual number carries a value and its derivatives with
// respect to two seeded variables; arithmetic and the elementary functions the terms use
// propagate them by the chain rule. Kept here rather than Eigen's AutoDiffScalar so that the
// header-only dynamics need no Eigen; tests/test_terms.cpp checks it against AutoDiffScalar.
#pragma once

#include <cmath>

namespace armfit {

template <typename S>
struct Dual {
  S v{};       ///< value
  S d[2]{};    ///< derivatives by the two seeded variables

  Dual() = default;
  Dual(const S& value) : v(value) {}  // NOLINT: constants convert implicitly, as T(0.05) in terms
  Dual(const S& value, const S& d0, const S& d1) : v(value), d{d0, d1} {}

  Dual operator-() const { return {-v, -d[0], -d[1]}; }
  Dual& operator+=(const Dual& o) { return *this = *this + o; }
  Dual& operator-=(const Dual& o) { return *this = *this - o; }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }

  friend Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d[0] + b.d[0], a.d[1] + b.d[1]}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d[0] - b.d[0], a.d[1] - b.d[1]}; }
  friend Dual operator*(const Dual& a, const Dual& b) {
    return {a.v * b.v, a.d[0] * b.v + a.v * b.d[0], a.d[1] * b.v + a.v * b.d[1]};
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const S q = a.v / b.v;
    return {q, (a.d[0] - q * b.d[0]) / b.v, (a.d[1] - q * b.d[1]) / b.v};
  }
  // Comparisons look at values only (a branch of a piecewise law).
  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }

  /// Scales both derivatives by f' (the chain rule of a unary function with value fv).
  static Dual chain(const S& fv, const S& fprime, const Dual& x) { return {fv, fprime * x.d[0], fprime * x.d[1]}; }
};

template <typename S>
Dual<S> exp(const Dual<S>& x) {
  using std::exp;
  const S e = exp(x.v);
  return Dual<S>::chain(e, e, x);
}
template <typename S>
Dual<S> log(const Dual<S>& x) {
  using std::log;
  return Dual<S>::chain(log(x.v), S(1) / x.v, x);
}
template <typename S>
Dual<S> sqrt(const Dual<S>& x) {
  using std::sqrt;
  const S r = sqrt(x.v);
  return Dual<S>::chain(r, S(0.5) / r, x);
}
template <typename S>
Dual<S> sin(const Dual<S>& x) {
  using std::cos;
  using std::sin;
  return Dual<S>::chain(sin(x.v), cos(x.v), x);
}
template <typename S>
Dual<S> cos(const Dual<S>& x) {
  using std::cos;
  using std::sin;
  return Dual<S>::chain(cos(x.v), -sin(x.v), x);
}
template <typename S>
Dual<S> tanh(const Dual<S>& x) {
  using std::tanh;
  const S t = tanh(x.v);
  return Dual<S>::chain(t, S(1) - t * t, x);
}
template <typename S>
Dual<S> cosh(const Dual<S>& x) {
  using std::cosh;
  using std::sinh;
  return Dual<S>::chain(cosh(x.v), sinh(x.v), x);
}
template <typename S>
Dual<S> fabs(const Dual<S>& x) {
  return x.v < S(0) ? -x : x;
}
template <typename S>
Dual<S> abs(const Dual<S>& x) {
  return fabs(x);
}

}  // namespace armfit
