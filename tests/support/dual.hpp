// Forward-mode dual numbers, value + eps * derivative with eps^2 = 0: a scalar the generated
// headers' templates accept (T(0.5), +, -, *, /, comparisons, sin, cos, exp, tanh), so that
// evaluating a generated function at a dual state gives its exact directional derivative alongside
// its value, to rounding. The reference the generated derivative functions are checked against.
#pragma once

#include <cmath>

namespace dyngen_test {

struct Dual {
  double value = 0, derivative = 0;

  Dual() = default;
  explicit Dual(double v, double d = 0) : value(v), derivative(d) {}

  Dual operator-() const { return Dual(-value, -derivative); }
  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }

  friend Dual operator+(const Dual& a, const Dual& b) {
    return Dual(a.value + b.value, a.derivative + b.derivative);
  }
  friend Dual operator-(const Dual& a, const Dual& b) {
    return Dual(a.value - b.value, a.derivative - b.derivative);
  }
  friend Dual operator*(const Dual& a, const Dual& b) {
    return Dual(a.value * b.value, a.derivative * b.value + a.value * b.derivative);
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    return Dual(a.value / b.value,
                (a.derivative * b.value - a.value * b.derivative) / (b.value * b.value));
  }
  // Comparisons by value: the branches of the Coulomb friction, constant in a neighbourhood.
  friend bool operator<(const Dual& a, const Dual& b) { return a.value < b.value; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.value > b.value; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.value <= b.value; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.value >= b.value; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.value == b.value; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.value != b.value; }
};

// Found by argument-dependent lookup from the headers' `using std::sin; ... sin(q[0])`.
inline Dual sin(const Dual& a) { return Dual(std::sin(a.value), std::cos(a.value) * a.derivative); }
inline Dual cos(const Dual& a) {
  return Dual(std::cos(a.value), -std::sin(a.value) * a.derivative);
}
inline Dual sqrt(const Dual& a) {
  const double root = std::sqrt(a.value);
  return Dual(root, a.derivative / (2 * root));
}
// The smooth Coulomb friction models (a header whose robot has one calls them).
inline Dual exp(const Dual& a) {
  const double e = std::exp(a.value);
  return Dual(e, e * a.derivative);
}
inline Dual tanh(const Dual& a) {
  const double t = std::tanh(a.value);
  return Dual(t, (1 - t * t) * a.derivative);
}

}  // namespace dyngen_test
