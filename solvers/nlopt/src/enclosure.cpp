#include "intervote/nlopt/enclosure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "outward_interval.hpp"

namespace intervote::nlopt {

namespace {

using detail::Interval;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Interval boost_of(const Enclosure& a) {
  return Interval(a.lower(), a.upper());
}

// Back from Boost. A NaN bound comes from inf * 0 or inf - inf: any value, maybe undefined.
// An infinite bound means a point may give an infinite double, which the next operation may
// turn into NaN: maybe undefined too.
Enclosure from_boost(const Interval& r, bool undefined) {
  const double lo = r.lower(), hi = r.upper();
  if (std::isnan(lo) || std::isnan(hi)) return Enclosure::whole();
  return {lo, hi, undefined || std::isinf(lo) || std::isinf(hi)};
}

bool either_empty(const Enclosure& a, const Enclosure& b) {
  return a.empty() || b.empty();
}
bool either_undefined(const Enclosure& a, const Enclosure& b) {
  return a.maybe_undefined() || b.maybe_undefined();
}

// The part of x inside [lo, hi] (the domain of a function), as a Boost interval; `cut` tells
// whether some of x lay outside.
Interval clip(const Enclosure& x, double lo, double hi, bool& cut) {
  cut = x.lower() < lo || x.upper() > hi;
  return Interval(std::max(x.lower(), lo), std::min(x.upper(), hi));
}

template <class F>
Enclosure unary(const Enclosure& x, F f) {
  if (x.empty()) return Enclosure::undefined();
  return from_boost(f(boost_of(x)), x.maybe_undefined());
}

// A function defined on [lo, hi]: undefined where x leaves it.
template <class F>
Enclosure on_domain(const Enclosure& x, double lo, double hi, F f) {
  if (x.empty() || x.upper() < lo || x.lower() > hi) return Enclosure::undefined();
  bool cut = false;
  const Interval r = f(clip(x, lo, hi, cut));
  return from_boost(r, x.maybe_undefined() || cut);
}

Interval log_of(const Interval& x) {
  return boost::numeric::log(x);
}

}  // namespace

Enclosure::Enclosure(double lo, double hi, bool maybe_undefined)
    : lo_(lo), hi_(hi), undefined_(maybe_undefined) {
  if (!(lo <= hi)) {
    lo_ = hi_ = kNaN;
    undefined_ = true;
  }
}

Enclosure Enclosure::whole() {
  return {-kInf, kInf, true};
}
Enclosure Enclosure::undefined() {
  return {kNaN, kNaN, true};
}

Enclosure operator-(const Enclosure& a) {
  if (a.empty()) return a;
  return {-a.upper(), -a.lower(), a.maybe_undefined()};
}

Enclosure operator+(const Enclosure& a, const Enclosure& b) {
  if (either_empty(a, b)) return Enclosure::undefined();
  return from_boost(boost_of(a) + boost_of(b), either_undefined(a, b));
}

Enclosure operator-(const Enclosure& a, const Enclosure& b) {
  if (either_empty(a, b)) return Enclosure::undefined();
  return from_boost(boost_of(a) - boost_of(b), either_undefined(a, b));
}

Enclosure operator*(const Enclosure& a, const Enclosure& b) {
  if (either_empty(a, b)) return Enclosure::undefined();
  return from_boost(boost_of(a) * boost_of(b), either_undefined(a, b));
}

Enclosure operator/(const Enclosure& a, const Enclosure& b) {
  if (either_empty(a, b)) return Enclosure::undefined();
  if (b.lower() <= 0 && 0 <= b.upper()) return Enclosure::whole();
  return from_boost(boost_of(a) / boost_of(b), either_undefined(a, b));
}

Enclosure& operator+=(Enclosure& a, const Enclosure& b) {
  return a = a + b;
}
Enclosure& operator-=(Enclosure& a, const Enclosure& b) {
  return a = a - b;
}
Enclosure& operator*=(Enclosure& a, const Enclosure& b) {
  return a = a * b;
}
Enclosure& operator/=(Enclosure& a, const Enclosure& b) {
  return a = a / b;
}

Enclosure sin(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::sin(v); });
}
Enclosure cos(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::cos(v); });
}
// Boost answers the whole line when the reduced interval may reach a pole.
Enclosure tan(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::tan(v); });
}
Enclosure asin(const Enclosure& x) {
  return on_domain(x, -1, 1, [](const Interval& v) { return boost::numeric::asin(v); });
}
Enclosure acos(const Enclosure& x) {
  return on_domain(x, -1, 1, [](const Interval& v) { return boost::numeric::acos(v); });
}
Enclosure atan(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::atan(v); });
}

Enclosure atan2(const Enclosure& y, const Enclosure& x) {
  if (either_empty(x, y)) return Enclosure::undefined();
  const bool undefined = either_undefined(x, y);
  const Interval half_pi = boost::numeric::interval_lib::pi_half<Interval>();
  const Interval pi = boost::numeric::interval_lib::pi<Interval>();
  // Away from the branch cut (x <= 0, y = 0) atan2 is an atan of a quotient plus a constant.
  if (x.lower() > 0) return from_boost(boost::numeric::atan(boost_of(y) / boost_of(x)), undefined);
  if (y.lower() > 0)
    return from_boost(half_pi - boost::numeric::atan(boost_of(x) / boost_of(y)), undefined);
  if (y.upper() < 0)
    return from_boost(-half_pi - boost::numeric::atan(boost_of(x) / boost_of(y)), undefined);
  const bool origin = x.upper() >= 0 && y.lower() <= 0 && y.upper() >= 0;
  return {-pi.upper(), pi.upper(), undefined || origin};
}

Enclosure sinh(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::sinh(v); });
}
Enclosure cosh(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::cosh(v); });
}
Enclosure tanh(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::tanh(v); });
}
Enclosure asinh(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::asinh(v); });
}
Enclosure acosh(const Enclosure& x) {
  return on_domain(x, 1, kInf, [](const Interval& v) { return boost::numeric::acosh(v); });
}
Enclosure atanh(const Enclosure& x) {
  return on_domain(x, -1, 1, [](const Interval& v) { return boost::numeric::atanh(v); });
}
Enclosure exp(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::exp(v); });
}

Enclosure log(const Enclosure& x) {
  if (x.empty() || x.upper() < 0) return Enclosure::undefined();
  // log(0) is -inf in double: keep that value in the enclosure, and mark it.
  if (x.upper() == 0) return {-kInf, -kInf, true};
  return on_domain(x, 0, kInf, log_of);
}
Enclosure log2(const Enclosure& x) {
  return log(x) / from_boost(log_of(Interval(2.0)), false);
}
Enclosure log10(const Enclosure& x) {
  return log(x) / from_boost(log_of(Interval(10.0)), false);
}

Enclosure sqrt(const Enclosure& x) {
  return on_domain(x, 0, kInf, [](const Interval& v) { return boost::numeric::sqrt(v); });
}
Enclosure abs(const Enclosure& x) {
  return unary(x, [](const Interval& v) { return boost::numeric::abs(v); });
}
Enclosure fabs(const Enclosure& x) {
  return abs(x);
}

Enclosure pow(const Enclosure& x, const Enclosure& y) {
  if (either_empty(x, y)) return Enclosure::undefined();
  const bool undefined = either_undefined(x, y);
  const double n = y.lower();
  if (n == y.upper() && n == std::nearbyint(n) && std::fabs(n) < 1e9) {
    if (n == 0) return {1, 1, undefined};
    if (n < 0 && x.lower() <= 0 && 0 <= x.upper()) return Enclosure::whole();
    return from_boost(boost::numeric::pow(boost_of(x), static_cast<int>(n)), undefined);
  }
  if (x.lower() > 0)
    return from_boost(boost::numeric::exp(boost_of(y) * log_of(boost_of(x))), undefined);
  // 0^y is 0 for y > 0: the positive part joined with 0. Negative bases, or y that may be
  // <= 0 at 0, leave no bound.
  if (x.lower() == 0 && y.lower() > 0 && x.upper() > 0) {
    const Interval pos(std::numeric_limits<double>::min(), x.upper());
    const Interval r = boost::numeric::exp(boost_of(y) * log_of(pos));
    return from_boost(Interval(0.0, r.upper()), undefined);
  }
  if (x.lower() == 0 && x.upper() == 0 && y.lower() > 0) return {0, 0, undefined};
  return Enclosure::whole();
}
Enclosure pow(const Enclosure& x, double y) {
  return pow(x, Enclosure(y));
}

Enclosure min(const Enclosure& a, const Enclosure& b) {
  if (either_empty(a, b)) return Enclosure::undefined();
  return {std::min(a.lower(), b.lower()), std::min(a.upper(), b.upper()), either_undefined(a, b)};
}
Enclosure max(const Enclosure& a, const Enclosure& b) {
  if (either_empty(a, b)) return Enclosure::undefined();
  return {std::max(a.lower(), b.lower()), std::max(a.upper(), b.upper()), either_undefined(a, b)};
}

Enclosure sign(const Enclosure& x) {
  if (x.empty()) return x;
  auto s = [](double v) { return v < 0 ? -1.0 : v > 0 ? 1.0 : 0.0; };
  return {s(x.lower()), s(x.upper()), x.maybe_undefined()};
}
Enclosure rint(const Enclosure& x) {
  if (x.empty()) return x;
  return {std::floor(detail::next_down(x.lower() + 0.5)),
          std::floor(detail::next_up(x.upper() + 0.5)), x.maybe_undefined()};
}

Enclosure hull(const Enclosure& a, const Enclosure& b) {
  if (a.empty()) return b.empty() ? a : Enclosure(b.lower(), b.upper(), true);
  if (b.empty()) return {a.lower(), a.upper(), true};
  return {std::min(a.lower(), b.lower()), std::max(a.upper(), b.upper()), either_undefined(a, b)};
}

// Kleene conjunction. Where both sides are defined the result is max(g1, g2); where one side is
// undefined it is the other side when that side is false (> 0), and undefined otherwise.
Enclosure both(const Enclosure& g1, const Enclosure& g2) {
  Enclosure r = either_empty(g1, g2) ? Enclosure::undefined() : max(g1, g2);
  bool undefined = false;
  auto false_part = [&](const Enclosure& g, const Enclosure& other) {
    if (!other.maybe_undefined()) return;
    if (!g.empty() && g.upper() > 0) {
      const Enclosure part(std::max(g.lower(), 0.0), g.upper(), g.maybe_undefined());
      r = r.empty() ? part : hull(r, part);
    }
    if (g.maybe_undefined() || g.empty() || g.lower() <= 0) undefined = true;
  };
  false_part(g1, g2);
  false_part(g2, g1);
  if (r.empty()) return r;
  return {r.lower(), r.upper(), undefined};
}

// Kleene disjunction: min(g1, g2) where both are defined, the defined side where it is true.
Enclosure either(const Enclosure& g1, const Enclosure& g2) {
  Enclosure r = either_empty(g1, g2) ? Enclosure::undefined() : min(g1, g2);
  bool undefined = false;
  auto true_part = [&](const Enclosure& g, const Enclosure& other) {
    if (!other.maybe_undefined()) return;
    if (!g.empty() && g.lower() <= 0) {
      const Enclosure part(g.lower(), std::min(g.upper(), 0.0), g.maybe_undefined());
      r = r.empty() ? part : hull(r, part);
    }
    if (g.maybe_undefined() || g.empty() || g.upper() > 0) undefined = true;
  };
  true_part(g1, g2);
  true_part(g2, g1);
  if (r.empty()) return r;
  return {r.lower(), r.upper(), undefined};
}

double both(double g1, double g2) {
  if (std::isnan(g1)) return g2 > 0 ? g2 : kNaN;
  if (std::isnan(g2)) return g1 > 0 ? g1 : kNaN;
  return std::max(g1, g2);
}
double either(double g1, double g2) {
  if (std::isnan(g1)) return g2 <= 0 ? g2 : kNaN;
  if (std::isnan(g2)) return g1 <= 0 ? g1 : kNaN;
  return std::min(g1, g2);
}

}  // namespace intervote::nlopt
