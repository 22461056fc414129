#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "intervote/detail/small_vector.hpp"

namespace intervote::linear::detail {

// Error-free transformations: a * b = x + y and a + b = x + y exactly (no underflow or
// overflow: callers check the exponents).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  y = (a - (x - bv)) + (b - bv);
}

// The exact sign of a sum of doubles: Shewchuk's grow-expansion, dropping zeros; the sign of a
// non-overlapping expansion is the sign of its largest component (the last one).
inline int sum_sign(std::span<const double> terms) {
  boost::container::small_vector<double, 32> e(terms.size());
  std::size_t n = 0;
  for (double t : terms) {
    if (t == 0) continue;
    double q = t;
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k) {
      double hi, lo;
      two_sum(q, e[k], hi, lo);
      q = hi;
      if (lo != 0) e[m++] = lo;
    }
    if (q != 0) e[m++] = q;
    n = m;
  }
  if (n == 0) return 0;
  return e[n - 1] > 0 ? 1 : -1;
}

// Whether a value's magnitude keeps products of up to three such values exact in two-product
// form (no underflow or overflow in the error terms).
inline bool tame(double v) {
  const double m = std::fabs(v);
  return v == 0 || (m > 0x1p-300 && m < 0x1p300);
}

}  // namespace intervote::linear::detail
