#pragma once

// Domains, boxes and random boxes shared by the intervote::nlopt tests. Expected values are
// written by hand in each test; nothing here computes one.

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/geometry/domain.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/nlopt/scenario.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote {
inline void PrintTo(const Interval& v, std::ostream* os) {
  *os << "[" << v.lo << ", " << v.hi << "]";
}
inline void PrintTo(Verdict v, std::ostream* os) {
  *os << (v == Verdict::inside ? "inside" : v == Verdict::outside ? "outside" : "boundary");
}
}  // namespace intervote

namespace nltest {

using intervote::Box;
using intervote::Component;
using intervote::Domain;
using intervote::Interval;
using intervote::Point;

// The core's kinds and intervote::nlopt's (the restriction kind "where", the selector
// "consensus"), built once.
inline const intervote::Registry& nlopt_registry() {
  static const intervote::Registry r = [] {
    intervote::Registry out = intervote::core_registry();
    intervote::nlopt::register_kinds(out);
    return out;
  }();
  return r;
}

// The paper's action: speed in [0, 20] (wider than the paper's 3, so that s * tan(h) < 10
// bites), heading in [0, 360) circular.
inline std::shared_ptr<const Domain> speed_heading() {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 360, true}});
}

// x, y, z in [-4, 4].
inline std::shared_ptr<const Domain> xyz() {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"x", -4, 4, false}, {"y", -4, 4, false}, {"z", -4, 4, false}});
}

// x, y in [lo, hi].
inline std::shared_ptr<const Domain> xy(double lo = -1, double hi = 1) {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"x", lo, hi, false}, {"y", lo, hi, false}});
}

inline Box box(std::initializer_list<Interval> v) {
  return Box(v.begin(), v.end());
}

// A random box of the domain: widths from the whole component down to 2^-10 of it; arcs may
// pass through the seam.
inline Box random_box(const Domain& d, intervote::Rng& rng) {
  Box b(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    const double w = c.width() * std::ldexp(rng.uniform(), -static_cast<int>(rng.index(11)));
    if (c.circular) {
      const double lo = c.min + rng.uniform() * c.width();
      double hi = lo + w;
      if (hi >= c.max) hi -= c.width();
      if (hi == c.min && hi != lo) hi = c.max;
      b[i] = {lo, hi};
    } else {
      const double lo = c.min + rng.uniform() * (c.width() - w);
      b[i] = {lo, std::min(lo + w, c.max)};
    }
  }
  return b;
}

// A point of the box: its corners for k < 2^n, then uniform (along the arc on a circle).
inline Point sample(const Domain& d, const Box& b, intervote::Rng& rng, int k) {
  Point x(d.size());
  const int n = static_cast<int>(d.size());
  for (int i = 0; i < n; ++i) {
    const Component& c = d[i];
    const Interval& v = b[i];
    const double w = intervote::width(c, v);
    double t = k < (1 << n) ? ((k >> i) & 1) : rng.uniform();
    double xi = t >= 1 ? v.hi : v.lo + t * w;
    if (!c.circular && xi > v.hi) xi = v.hi;
    x[i] = c.circular ? intervote::wrap(c, xi) : xi;
  }
  return x;
}

}  // namespace nltest
