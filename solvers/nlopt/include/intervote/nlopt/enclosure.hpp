#pragma once

#include <limits>

namespace intervote::nlopt {

// An enclosure of a real-valued function over a box: every value the function takes at a point
// of the box where it is defined lies in [lower(), upper()] (bounds rounded outward), and
// maybe_undefined() says some point of the box may leave it undefined (the square root of a
// negative number, a division by zero, an infinite intermediate value). An empty enclosure
// (lower() > upper(); both NaN) is undefined at every point of the box.
//
// It is the interval type of a nonlinear restriction's box evaluation, and the numeric type a
// C++ callable is instantiated with next to double (see PredicateRestriction). The operations
// below are found by argument-dependent lookup, so one generic body serves both types:
//
//   auto g = [](auto x) { return x[0] * tan(x[1] * (std::numbers::pi / 180)) - 10; };
//
// Soundness: + - * / and sqrt are rounded to nearest and moved one ulp outward (an IEEE result
// is within half an ulp); the other functions come from glibc's libm in round-to-nearest and are
// moved at least 9 ulps outward (the glibc manual documents that its test suite flags errors
// above 9 ulps; the x86_64 tables list at most 2 ulps for these functions in double). No
// rounding mode is ever changed, so evaluation is safe on any thread. tan() over an interval
// that may hold a pole is the whole line, and is marked maybe undefined.
class Enclosure {
 public:
  // The constant 0.
  Enclosure() = default;
  // A constant, exactly.
  explicit Enclosure(double v) : lo_(v), hi_(v), undefined_(v != v) {}
  // [lo, hi]; lo > hi or a NaN bound gives the empty enclosure.
  Enclosure(double lo, double hi, bool maybe_undefined = false);

  // [-inf, inf]: any value, maybe undefined.
  static Enclosure whole();
  // Undefined at every point (empty).
  static Enclosure undefined();

  double lower() const { return lo_; }
  double upper() const { return hi_; }
  bool empty() const { return !(lo_ <= hi_); }
  bool maybe_undefined() const { return undefined_; }
  // Whether v lies in [lower(), upper()].
  bool contains(double v) const { return lo_ <= v && v <= hi_; }

 private:
  double lo_ = 0.0;
  double hi_ = 0.0;
  bool undefined_ = false;
};

Enclosure operator-(const Enclosure& a);
Enclosure operator+(const Enclosure& a, const Enclosure& b);
Enclosure operator-(const Enclosure& a, const Enclosure& b);
Enclosure operator*(const Enclosure& a, const Enclosure& b);
// A divisor that may be 0 gives the whole line, maybe undefined (x / 0 has no real value).
Enclosure operator/(const Enclosure& a, const Enclosure& b);
inline Enclosure operator+(const Enclosure& a, double b) {
  return a + Enclosure(b);
}
inline Enclosure operator+(double a, const Enclosure& b) {
  return Enclosure(a) + b;
}
inline Enclosure operator-(const Enclosure& a, double b) {
  return a - Enclosure(b);
}
inline Enclosure operator-(double a, const Enclosure& b) {
  return Enclosure(a) - b;
}
inline Enclosure operator*(const Enclosure& a, double b) {
  return a * Enclosure(b);
}
inline Enclosure operator*(double a, const Enclosure& b) {
  return Enclosure(a) * b;
}
inline Enclosure operator/(const Enclosure& a, double b) {
  return a / Enclosure(b);
}
inline Enclosure operator/(double a, const Enclosure& b) {
  return Enclosure(a) / b;
}
Enclosure& operator+=(Enclosure& a, const Enclosure& b);
Enclosure& operator-=(Enclosure& a, const Enclosure& b);
Enclosure& operator*=(Enclosure& a, const Enclosure& b);
Enclosure& operator/=(Enclosure& a, const Enclosure& b);

Enclosure sin(const Enclosure& x);
Enclosure cos(const Enclosure& x);
Enclosure tan(const Enclosure& x);
Enclosure asin(const Enclosure& x);
Enclosure acos(const Enclosure& x);
Enclosure atan(const Enclosure& x);
// atan2(y, x), in [-pi, pi]; undefined at (0, 0).
Enclosure atan2(const Enclosure& y, const Enclosure& x);
Enclosure sinh(const Enclosure& x);
Enclosure cosh(const Enclosure& x);
Enclosure tanh(const Enclosure& x);
Enclosure asinh(const Enclosure& x);
Enclosure acosh(const Enclosure& x);
Enclosure atanh(const Enclosure& x);
Enclosure exp(const Enclosure& x);
// Natural logarithm; undefined at 0 and below.
Enclosure log(const Enclosure& x);
Enclosure log2(const Enclosure& x);
Enclosure log10(const Enclosure& x);
Enclosure sqrt(const Enclosure& x);
Enclosure abs(const Enclosure& x);
Enclosure fabs(const Enclosure& x);
// x^y: an integer constant y works for any x (undefined at 0 when y < 0); otherwise x > 0.
Enclosure pow(const Enclosure& x, const Enclosure& y);
Enclosure pow(const Enclosure& x, double y);
Enclosure min(const Enclosure& a, const Enclosure& b);
Enclosure max(const Enclosure& a, const Enclosure& b);
// -1, 0 or 1; round half up (floor(x + 0.5)), as muparser's sign and rint.
Enclosure sign(const Enclosure& x);
Enclosure rint(const Enclosure& x);

// The smallest enclosure containing both (maybe undefined if either is).
Enclosure hull(const Enclosure& a, const Enclosure& b);

// Predicates in g(x) <= 0 form with Kleene's three-valued logic: `both` is the conjunction
// (g1 <= 0 && g2 <= 0: a point where one side is undefined is false when the other side is
// false, undefined otherwise), `either` the disjunction (true when the defined side is true).
// On doubles NaN is "undefined".
Enclosure both(const Enclosure& g1, const Enclosure& g2);
Enclosure either(const Enclosure& g1, const Enclosure& g2);
double both(double g1, double g2);
double either(double g1, double g2);

}  // namespace intervote::nlopt
