#pragma once

// Backward projections of the predicate language's operations, over closed intervals
// (detail::Interval, outward rounded; an empty interval is a NaN pair). Each `inverse_*(x, z)`
// gives the hull of the x in the argument's range whose image can lie in z (narrowed to x where
// the argument is passed); the bool ones narrow their arguments in place and return false when
// one becomes empty. Soundness is the contract: a value that can give a result in z is kept.

#include <cmath>
#include <limits>

#include "outward_interval.hpp"

namespace intervote::nlopt::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline bool is_empty(const Interval& x) {
  return !(x.lower() <= x.upper());
}
inline bool contains(const Interval& x, double v) {
  return x.lower() <= v && v <= x.upper();
}
inline Interval meet(const Interval& a, const Interval& b) {
  if (is_empty(a) || is_empty(b)) return Interval::empty();
  const double lo = std::max(a.lower(), b.lower()), hi = std::min(a.upper(), b.upper());
  return lo <= hi ? Interval(lo, hi) : Interval::empty();
}
inline Interval join(const Interval& a, const Interval& b) {
  if (is_empty(a)) return b;
  if (is_empty(b)) return a;
  return {std::min(a.lower(), b.lower()), std::max(a.upper(), b.upper())};
}
// A result of Boost's arithmetic on non-empty operands: a NaN bound comes from 0 * inf or
// inf - inf and means "no bound".
inline Interval fix(const Interval& r) {
  const double lo = r.lower(), hi = r.upper();
  return {std::isnan(lo) ? -kInf : lo, std::isnan(hi) ? kInf : hi};
}
// x narrowed to `by`; false when nothing is left.
inline bool narrow(Interval& x, const Interval& by) {
  x = meet(x, by);
  return !is_empty(x);
}

// The x of `x` with x * y in z for some y of `y`.
Interval solve_mul(const Interval& x, const Interval& z, const Interval& y);
// x^n in z (n an integer), x^c in z (c a non-integer constant: x >= 0).
Interval inverse_power(const Interval& x, const Interval& z, int n);
Interval inverse_real_power(const Interval& z, double c);
// a^b = z with a variable exponent (a > 0, as exp(b ln a)); narrows a and b.
bool inverse_general_power(Interval& a, Interval& b, const Interval& z);

Interval inverse_sin(const Interval& x, const Interval& z);
Interval inverse_cos(const Interval& x, const Interval& z);
// tan x in z, branch by branch (the poles are closure points of both neighbouring branches).
Interval inverse_tan(const Interval& x, const Interval& z);
Interval inverse_asin(const Interval& z);
Interval inverse_acos(const Interval& z);
Interval inverse_atan(const Interval& z);

// Increasing functions with f(+-inf) = +-inf (the inverses of sinh and asinh).
enum class Fn1 { sinh, asinh, exp, exp2, exp10 };
Interval monotone(const Interval& z, Fn1 f);
Interval inverse_cosh(const Interval& x, const Interval& z);
Interval inverse_tanh(const Interval& z);
Interval inverse_acosh(const Interval& z);
Interval inverse_atanh(const Interval& z);
Interval inverse_exp(const Interval& z);
// ln, log2, log10 (`power` is exp, exp2 or exp10): x = base^z, x >= 0.
Interval inverse_log(const Interval& z, Fn1 power);
Interval inverse_sqrt(const Interval& z);
Interval inverse_abs(const Interval& x, const Interval& z);
Interval inverse_sign(const Interval& z);
Interval inverse_rint(const Interval& z);

// atan2(y, x) in z, quadrant by quadrant; min, max; angdiff (period p).
bool inverse_atan2(Interval& y, Interval& x, const Interval& z);
bool inverse_min(Interval& a, Interval& b, const Interval& z);
bool inverse_max(Interval& a, Interval& b, const Interval& z);
bool inverse_angdiff(Interval& a, Interval& b, const Interval& z, double period);
Interval forward_angdiff(const Interval& a, const Interval& b, double period);

}  // namespace intervote::nlopt::detail
