#include "intervote/restriction.hpp"

#include <cmath>
#include <limits>

namespace intervote {

double Restriction::clearance(const Domain& d, const Point& x) const {
  if (!admits(x)) return 0.0;
  // Along each axis, both ways: the farthest step (in widths) that stays admitted, found by
  // doubling from 1/1024 and then bisecting, capped at one whole width.
  double best = std::numeric_limits<double>::infinity();
  Point p = x;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    for (const double sign : {-1.0, 1.0}) {
      auto ok = [&](double t) {
        p[i] = c.circular ? wrap(c, x[i] + sign * t * c.width()) : x[i] + sign * t * c.width();
        const bool in = (c.circular || (p[i] >= c.min && p[i] <= c.max)) && admits(p);
        p[i] = x[i];
        return in;
      };
      const double cap = c.circular ? 0.5 : 1.0;
      double lo = 0, hi = 1.0 / 1024;
      while (hi < cap && ok(hi)) {
        lo = hi;
        hi *= 2;
      }
      if (hi >= cap && ok(cap)) continue;  // admitted all the way along this axis
      hi = std::min(hi, cap);
      for (int k = 0; k < 10; ++k) {
        const double mid = (lo + hi) / 2;
        (ok(mid) ? lo : hi) = mid;
      }
      best = std::min(best, lo);
    }
  }
  return best;
}

double Restriction::violation(const Domain& d, const Point& x) const {
  if (admits(x)) return 0.0;
  // Along each axis, both ways: the shortest step (in widths) to an admitted point, found by
  // doubling from 1/1024 up to a whole width (half the circle) and then bisecting.
  double best = std::numeric_limits<double>::infinity();
  Point p = x;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    for (const double sign : {-1.0, 1.0}) {
      auto ok = [&](double t) {
        p[i] = c.circular ? wrap(c, x[i] + sign * t * c.width()) : x[i] + sign * t * c.width();
        const bool in = (c.circular || (p[i] >= c.min && p[i] <= c.max)) && admits(p);
        p[i] = x[i];
        return in;
      };
      const double cap = c.circular ? 0.5 : 1.0;
      double lo = 0, hi = 1.0 / 1024;
      while (hi < cap && !ok(hi)) {
        lo = hi;
        hi *= 2;
      }
      hi = std::min(hi, cap);
      if (!ok(hi)) continue;  // nothing admitted along this axis
      for (int k = 0; k < 20; ++k) {
        const double mid = (lo + hi) / 2;
        (ok(mid) ? hi : lo) = mid;
      }
      best = std::min(best, hi);
    }
  }
  return best;
}

}  // namespace intervote
