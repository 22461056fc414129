#pragma once

// Boost.Interval with a rounding policy that never changes the FPU rounding mode: every
// operation is computed in round-to-nearest and its result moved outward (by one ulp, and only
// when it was inexact, for + - * / sqrt). Boost's own policies
// either lack the transcendental functions (the default) or call libm in directed rounding
// (rounded_transc_std), which glibc does not round in the requested direction.

#include <cmath>
#include <limits>

#include <boost/numeric/interval.hpp>

namespace intervote::nlopt::detail {

// One ulp outward: an IEEE basic operation is within half an ulp of the exact result.
inline double next_down(double y) {
  return std::nextafter(y, -std::numeric_limits<double>::infinity());
}
inline double next_up(double y) {
  return std::nextafter(y, std::numeric_limits<double>::infinity());
}

// At least 9 ulps outward (2^-48 |y| is 16 ulps of a normal y; 2^-1070 is 16 ulps of a
// subnormal one): the bound glibc's manual gives for its libm in round-to-nearest.
inline double libm_down(double y) {
  if (std::isnan(y)) return -std::numeric_limits<double>::infinity();
  if (y == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::max();
  if (y == -std::numeric_limits<double>::infinity()) return y;
  return next_down(y - std::fabs(y) * 0x1p-48 - 0x1p-1070);
}
inline double libm_up(double y) {
  if (std::isnan(y)) return std::numeric_limits<double>::infinity();
  if (y == -std::numeric_limits<double>::infinity()) return -std::numeric_limits<double>::max();
  if (y == std::numeric_limits<double>::infinity()) return y;
  return next_up(y + std::fabs(y) * 0x1p-48 + 0x1p-1070);
}

// The sign of the rounding error of an operation (exact result minus the rounded one): 0 when
// the operation was exact, NaN when it could not be determined. Error-free transformations
// (Knuth's TwoSum, Dekker's product) are exact in round-to-nearest away from overflow and
// underflow; outside that range the sign is "unknown" and both bounds move one ulp.
inline double sum_error(double a, double b, double s) {
  if (!std::isfinite(s)) return std::numeric_limits<double>::quiet_NaN();
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}
// Dekker's split-and-multiply: p + e = a * b exactly (|a|, |b| < 2^995, |p| > 2^-960).
inline double product_error(double a, double b, double p) {
  if (a == 0 || b == 0) return 0;
  const double m = std::fabs(p);
  if (!(m > 0x1p-960 && m < 0x1p995) || std::fabs(a) > 0x1p995 || std::fabs(b) > 0x1p995)
    return std::numeric_limits<double>::quiet_NaN();
  auto split = [](double v, double& hi, double& lo) {
    const double c = 134217729.0 * v;  // 2^27 + 1
    hi = c - (c - v);
    lo = v - hi;
  };
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

struct OutwardRounding {
  using rounding_mode = int;
  static void get_rounding_mode(rounding_mode&) {}
  static void set_rounding_mode(rounding_mode) {}
  static void upward() {}
  static void downward() {}
  static void to_nearest() {}
  void init() {}

  // r rounded to nearest with error sign e, as a lower / upper bound of the exact result.
  static double below(double r, double e) {
    if (std::isnan(r)) return r;
    return e == 0 || e > 0 ? r : next_down(r);
  }
  static double above(double r, double e) {
    if (std::isnan(r)) return r;
    return e == 0 || e < 0 ? r : next_up(r);
  }
  // Overflow to infinity from finite operands: the exact value is finite.
  static double finite_below(double r, double x, double y) {
    if (r == std::numeric_limits<double>::infinity() && std::isfinite(x) && std::isfinite(y))
      return std::numeric_limits<double>::max();
    return r;
  }
  static double finite_above(double r, double x, double y) {
    if (r == -std::numeric_limits<double>::infinity() && std::isfinite(x) && std::isfinite(y))
      return -std::numeric_limits<double>::max();
    return r;
  }
  // The exact quotient minus the rounded one, in sign: (x - q y) / y.
  static double quotient_error(double x, double y, double q) {
    if (!std::isfinite(q) || !std::isfinite(x) || !std::isfinite(y))
      return std::numeric_limits<double>::quiet_NaN();
    if (x == 0) return 0;
    const double p = q * y;
    const double e = product_error(q, y, p);
    if (std::isnan(e)) return e;
    const double r = (x - p) - e;  // x - p is exact (Sterbenz): p is within a factor 2 of x
    return y > 0 ? r : -r;
  }

  template <class U>
  double conv_down(const U& v) {
    const double d = static_cast<double>(v);
    return static_cast<U>(d) == v ? d : next_down(d);
  }
  template <class U>
  double conv_up(const U& v) {
    const double d = static_cast<double>(v);
    return static_cast<U>(d) == v ? d : next_up(d);
  }
  double add_down(double x, double y) {
    const double s = x + y;
    return below(finite_below(s, x, y), sum_error(x, y, s));
  }
  double add_up(double x, double y) {
    const double s = x + y;
    return above(finite_above(s, x, y), sum_error(x, y, s));
  }
  double sub_down(double x, double y) { return add_down(x, -y); }
  double sub_up(double x, double y) { return add_up(x, -y); }
  double mul_down(double x, double y) {
    const double p = x * y;
    return below(finite_below(p, x, y), std::isinf(p) ? 0 : product_error(x, y, p));
  }
  double mul_up(double x, double y) {
    const double p = x * y;
    return above(finite_above(p, x, y), std::isinf(p) ? 0 : product_error(x, y, p));
  }
  double div_down(double x, double y) {
    const double q = x / y;
    return below(finite_below(q, x, y), std::isinf(q) ? 0 : quotient_error(x, y, q));
  }
  double div_up(double x, double y) {
    const double q = x / y;
    return above(finite_above(q, x, y), std::isinf(q) ? 0 : quotient_error(x, y, q));
  }
  double median(double x, double y) { return (x + y) / 2; }
  double sqrt_down(double x) {
    const double r = std::sqrt(x);
    return below(r, x - r * r == 0 && product_error(r, r, r * r) == 0 ? 0 : -1);
  }
  double sqrt_up(double x) {
    const double r = std::sqrt(x);
    return above(r, x - r * r == 0 && product_error(r, r, r * r) == 0 ? 0 : 1);
  }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }

#define INTERVOTE_LIBM(f)        \
  double f##_down(double x) {    \
    return libm_down(std::f(x)); \
  }                              \
  double f##_up(double x) {      \
    return libm_up(std::f(x));   \
  }
  INTERVOTE_LIBM(exp)
  INTERVOTE_LIBM(log)
  INTERVOTE_LIBM(sin)
  INTERVOTE_LIBM(cos)
  INTERVOTE_LIBM(tan)
  INTERVOTE_LIBM(asin)
  INTERVOTE_LIBM(acos)
  INTERVOTE_LIBM(atan)
  INTERVOTE_LIBM(sinh)
  INTERVOTE_LIBM(cosh)
  INTERVOTE_LIBM(tanh)
  INTERVOTE_LIBM(asinh)
  INTERVOTE_LIBM(acosh)
  INTERVOTE_LIBM(atanh)
#undef INTERVOTE_LIBM
};

namespace bi = boost::numeric::interval_lib;
// checking_base: an empty interval is a NaN pair rather than an exception.
using Interval = boost::numeric::interval<
    double, bi::policies<bi::save_state_nothing<OutwardRounding>, bi::checking_base<double>>>;

}  // namespace intervote::nlopt::detail
