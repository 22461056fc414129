#pragma once

// Shared by the fuzz targets that restrict a box (fuzz_polygon, fuzz_linear): points drawn in
// the box, the test that a point lies on no restriction's boundary, and the case's domain and
// box printed for a finding.

#include <algorithm>
#include <cstdio>
#include <optional>

#include "intervote/geometry/box.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::fuzz {

// The domain's components and the box on each, on standard error (INTERVOTE_FUZZ_VERBOSE).
inline void describe_box(const Domain& d, const Box& b) {
  for (std::size_t i = 0; i < d.size(); ++i)
    std::fprintf(stderr, "%s [%g, %g]%s box [%.17g, %.17g]\n", d[i].name.c_str(), d[i].min,
                 d[i].max, d[i].circular ? " circular" : "", b[i].lo, b[i].hi);
}

// A point of the box drawn at random, off the domain's linear edges (where a polygon's
// admits() and the regions deliberately differ, see docs/architecture.md).
inline std::optional<Point> draw(const Domain& d, const Box& b, Rng& rng) {
  Point x(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double w = width(d[i], b[i]);
    x[i] = w == 0 ? b[i].lo : wrap(d[i], b[i].lo + w * rng.uniform());
    if (!d[i].circular && (x[i] == d[i].min || x[i] == d[i].max)) return std::nullopt;
  }
  return x;
}

// Whether every restriction certifies a small box around x as inside or outside its feasible
// set: x is on no restriction's boundary.
template <class Restrictions>
bool off_every_edge(const Domain& d, const Restrictions& restrictions, const Point& x) {
  Box around;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    const double eps = c.width() * 1e-6;
    around.push_back(c.circular
                         ? make_interval(c, x[i] - eps, x[i] + eps, false, "around")
                         : Interval{std::max(c.min, x[i] - eps), std::min(c.max, x[i] + eps)});
  }
  for (const auto& r : restrictions)
    if (r->classify(around) == Verdict::boundary) return false;
  return true;
}

}  // namespace intervote::fuzz
