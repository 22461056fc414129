#include "intervote/restriction/distances.hpp"

#include <cmath>
#include <limits>

namespace intervote {

namespace {

// Along each axis, both ways, the shortest step (in widths) from x to a point where admits()
// differs from its value at x: doubling from 1/1024 up to a whole width (half the circle), then
// bisecting. Infinity when it never differs.
double shortest_change(const Restriction& r, const Domain& d, const Point& x) {
  const bool at_x = r.admits(x);
  double best = std::numeric_limits<double>::infinity();
  Point p = x;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    for (const double sign : {-1.0, 1.0}) {
      // Whether the point t widths away along the axis differs (a point off the domain counts
      // as not admitted: the domain's edge bounds the clearance).
      auto differs = [&](double t) {
        p[i] = c.circular ? wrap(c, x[i] + sign * t * c.width()) : x[i] + sign * t * c.width();
        const bool admitted = (c.circular || (p[i] >= c.min && p[i] <= c.max)) && r.admits(p);
        p[i] = x[i];
        return admitted != at_x;
      };
      const double cap = c.circular ? 0.5 : 1.0;
      double lo = 0, hi = 1.0 / 1024;
      while (hi < cap && !differs(hi)) {
        lo = hi;
        hi *= 2;
      }
      hi = std::min(hi, cap);
      if (!differs(hi)) continue;  // no change along this axis, this way
      for (int k = 0; k < 20; ++k) {
        const double mid = (lo + hi) / 2;
        (differs(mid) ? hi : lo) = mid;
      }
      best = std::min(best, at_x ? lo : hi);  // the last admitted step / the first admitted one
    }
  }
  return best;
}

}  // namespace

double probed_clearance(const Restriction& r, const Domain& d, const Point& x) {
  return r.admits(x) ? shortest_change(r, d, x) : 0.0;
}

double probed_violation(const Restriction& r, const Domain& d, const Point& x) {
  return r.admits(x) ? 0.0 : shortest_change(r, d, x);
}

double clearance(const Restriction& r, const Domain& d, const Point& x) {
  const Distances* exact = r.distances();
  return exact ? exact->clearance(d, x) : probed_clearance(r, d, x);
}

double violation(const Restriction& r, const Domain& d, const Point& x) {
  const Distances* exact = r.distances();
  return exact ? exact->violation(d, x) : probed_violation(r, d, x);
}

}  // namespace intervote
