#pragma once

// Helpers of the polygon solver's tests: random polygons and boxes (fixed seeds), rectangles as
// polygon restrictions, and an independent point-in-polygon oracle in doubles (winding number
// and distance to the edges, written here from the definitions, not with CGAL).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "intervote/cgal/polygon_region.hpp"
#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "test_gen.hpp"

namespace ivcgal {

using intervote::Box;
using intervote::BoxRegion;
using intervote::BoxRestriction;
using intervote::Component;
using intervote::Domain;
using intervote::Interval;
using intervote::Point;
using intervote::RegionPtr;
using intervote::cgal::PolygonRegion;
using intervote::cgal::PolygonRestriction;
using Ring = PolygonRestriction::Ring;

using intervote::test_support::Gen;

inline double extent(const Component& c, const Interval& v) {
  if (!c.circular || v.lo <= v.hi) return v.hi - v.lo;
  return (c.max - v.lo) + (v.hi - c.min);
}

// x reduced into [min, max) of a circular component.
inline double on_circle(const Component& c, double x) {
  const double p = c.width();
  double t = std::fmod(x - c.min, p);
  if (t < 0) t += p;
  if (t >= p) t = 0;
  return c.min + t;
}

// The rectangle of two stored intervals as polygon coordinates: an arc through the seam is
// unrolled past max ([350, 10] becomes 350 .. 370), which the restriction maps back.
inline double unrolled_hi(const Component& c, const Interval& v) {
  return v.lo + extent(c, v);
}

inline std::shared_ptr<PolygonRestriction> rectangle(const std::shared_ptr<const Domain>& d,
                                                     std::size_t i, std::size_t j, const Box& b,
                                                     PolygonRestriction::Mode mode) {
  const Component &ci = (*d)[i], &cj = (*d)[j];
  const double x0 = b[i].lo, x1 = unrolled_hi(ci, b[i]);
  const double y0 = b[j].lo, y1 = unrolled_hi(cj, b[j]);
  return std::make_shared<PolygonRestriction>(d, std::array<std::string, 2>{ci.name, cj.name},
                                              Ring{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}},
                                              std::vector<Ring>{}, mode);
}

// A star-shaped polygon (simple by construction: the centre is in its kernel) around (cx, cy) with
// radii in [r0, r1] of the two scales, n vertices at increasing angles; reversed (clockwise) half
// of the time.
inline Ring star(Gen& g, double cx, double cy, double sx, double sy, double r0, double r1, int n) {
  // One vertex per sector of 2 pi / n: gaps stay below pi, so the centre sees every edge.
  std::vector<double> angles;
  const double offset = g.uni(0, 2 * 3.141592653589793);
  for (int k = 0; k < n; ++k)
    angles.push_back(offset + (k + g.uni(0.05, 0.95)) * 2 * 3.141592653589793 / n);
  Ring r;
  for (double a : angles) {
    const double rad = g.uni(r0, r1);
    r.push_back({cx + sx * rad * std::cos(a), cy + sy * rad * std::sin(a)});
  }
  if (g.chance(0.5)) std::reverse(r.begin(), r.end());
  return r;
}

// ---- the oracle -------------------------------------------------------------------------------

struct Oracle {
  Ring outer;
  std::vector<Ring> holes;
  std::size_t i = 0, j = 1;  // component of x and of y
  bool keep = true;
};

// Winding number of a closed ring around (x, y) (non-zero: inside); points on the boundary are
// not classified here: callers ask for a margin.
inline int winding(const Ring& r, double x, double y) {
  int w = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& a = r[k];
    const auto& b = r[(k + 1) % r.size()];
    const double cross = (b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1]);
    if (a[1] <= y) {
      if (b[1] > y && cross > 0) ++w;
    } else if (b[1] <= y && cross < 0) {
      --w;
    }
  }
  return w;
}

// Distance from (x, y) to the ring's edges, each axis divided by its scale.
inline double edge_distance(const Ring& r, double x, double y, double sx, double sy) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double ax = r[k][0] / sx, ay = r[k][1] / sy;
    const double bx = r[(k + 1) % r.size()][0] / sx, by = r[(k + 1) % r.size()][1] / sy;
    const double px = x / sx, py = y / sy;
    const double vx = bx - ax, vy = by - ay;
    double t = ((px - ax) * vx + (py - ay) * vy) / (vx * vx + vy * vy);
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(px - ax - t * vx, py - ay - t * vy));
  }
  return best;
}

// Whether x lies in the polygon set (outer minus holes) mapped onto the circle: +1 clearly in,
// -1 clearly out, 0 within `margin` (normalized) of its boundary.
inline int polygon_side(const Domain& d, const Oracle& o, const Point& x, double margin) {
  const Component &ci = d[o.i], &cj = d[o.j];
  const int ki = ci.circular ? 3 : 0, kj = cj.circular ? 3 : 0;
  bool in = false;
  for (int a = -ki; a <= ki; ++a)
    for (int b = -kj; b <= kj; ++b) {
      const double px = x[o.i] + a * (ci.circular ? ci.width() : 0.0);
      const double py = x[o.j] + b * (cj.circular ? cj.width() : 0.0);
      double dist = edge_distance(o.outer, px, py, ci.width(), cj.width());
      for (const Ring& h : o.holes)
        dist = std::min(dist, edge_distance(h, px, py, ci.width(), cj.width()));
      if (dist <= margin) return 0;
      bool here = winding(o.outer, px, py) != 0;
      for (const Ring& h : o.holes)
        here = here && winding(h, px, py) == 0;
      in = in || here;
    }
  return in ? 1 : -1;
}

// +1 when x is clearly admitted by the polygon restriction, -1 clearly not, 0 near the boundary.
inline int admits(const Domain& d, const Oracle& o, const Point& x, double margin) {
  const int s = polygon_side(d, o, x, margin);
  return o.keep ? s : -s;
}

// The same for a box restriction (the stored box, arcs modulo the period).
inline int admits(const Domain& d, const Box& b, bool keep, const Point& x, double margin) {
  bool in = true, near = false;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Component& c = d[k];
    const Interval& v = b[k];
    const double w = c.width();
    double lo_gap, hi_gap;  // signed: positive inside
    if (!c.circular) {
      lo_gap = (x[k] - v.lo) / w;
      hi_gap = (v.hi - x[k]) / w;
    } else {
      if (extent(c, v) >= w) continue;
      double t = std::fmod(x[k] - v.lo, w);
      if (t < 0) t += w;
      const double e = extent(c, v);
      if (t <= e) {
        lo_gap = t / w;
        hi_gap = (e - t) / w;
      } else {
        lo_gap = -(w - t) / w;
        hi_gap = -(t - e) / w;
      }
    }
    const double gap = std::min(lo_gap, hi_gap);
    if (std::fabs(gap) <= margin) near = true;
    if (gap < 0) in = false;
  }
  // A box: clearly in needs every component clearly in; clearly out needs one clearly out.
  if (in) return near ? 0 : (keep ? 1 : -1);
  bool clearly_out = false;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Component& c = d[k];
    const Interval& v = b[k];
    const double w = c.width();
    if (c.circular && extent(c, v) >= w) continue;
    double t = c.circular ? std::fmod(x[k] - v.lo, w) : x[k] - v.lo;
    if (c.circular && t < 0) t += w;
    const double e = extent(c, v);
    const double out_by = c.circular ? std::min(t - e, w - t) : std::max(v.lo - x[k], x[k] - v.hi);
    if (out_by / w > margin) clearly_out = true;
  }
  if (!clearly_out) return 0;
  return keep ? -1 : 1;
}

inline std::string describe(const Ring& r) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (const auto& v : r)
    os << "[" << v[0] << "," << v[1] << "]";
  os << "]";
  return os.str();
}

inline std::string describe(const Point& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(";
  for (std::size_t k = 0; k < p.size(); ++k)
    os << (k ? ", " : "") << p[k];
  os << ")";
  return os.str();
}

inline std::string describe(const Box& b) {
  std::ostringstream os;
  os.precision(17);
  for (std::size_t k = 0; k < b.size(); ++k)
    os << (k ? " x " : "") << "[" << b[k].lo << "," << b[k].hi << "]";
  return os.str();
}

}  // namespace ivcgal
