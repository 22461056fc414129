#pragma once

// Random cases and independent geometry for the property tests. The geometry here is written
// from the definitions (overlap lengths by rotating arcs, membership modulo the period, gaps
// between arcs), not with the library's helpers, so that it can check them. An arc is stored as
// the user writes it (lo in [min, max), hi in [min, max], lo > hi through the seam, [min, max]
// the whole circle); this file reads it as lo .. lo + extent on an unrolled line, with the
// extent computed here (`extent`), never by the library.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "test_gen.hpp"

namespace ivprop {

using intervote::Box;
using intervote::BoxRegion;
using intervote::BoxRestriction;
using intervote::Component;
using intervote::Domain;
using intervote::Interval;
using intervote::Point;
using intervote::RegionPtr;
using Mode = BoxRestriction::Mode;

// ---- random generation --------------------------------------------------------------------------

using intervote::test_support::Gen;

inline std::shared_ptr<const Domain> random_domain(Gen& g, bool grid) {
  const long n = g.integer(1, 4);
  std::vector<Component> cs;
  for (long i = 0; i < n; ++i) {
    std::string name = std::to_string(i);
    name.insert(0, 1, 'c');  // not "c" + ...: GCC 12 warns falsely (-Wrestrict) on that at -O3
    if (g.chance(0.4)) {
      const long kind = g.integer(0, 2);
      if (kind == 0) cs.push_back({name, 0, 360, true});
      if (kind == 1) cs.push_back({name, -180, 180, true});
      if (kind == 2) cs.push_back({name, 0, grid ? 10 : 2 * 3.141592653589793, true});
    } else if (grid) {
      const double lo = static_cast<double>(g.integer(-5, 5));
      cs.push_back({name, lo, lo + static_cast<double>(g.integer(1, 20)), false});
    } else {
      const double lo = g.uni(-5, 5);
      cs.push_back({name, lo, lo + g.uni(0.5, 20), false});
    }
  }
  return std::make_shared<const Domain>(std::move(cs));
}

inline double value(Gen& g, bool grid, double lo, double hi) {
  return grid ? static_cast<double>(
                    g.integer(static_cast<long>(std::ceil(lo)), static_cast<long>(std::floor(hi))))
              : g.uni(lo, hi);
}

// A proposal, in the stored form, inside the domain. An arc that ends at the seam is written
// with hi = max or (as a C++ caller may) hi = min.
inline Box random_proposal(Gen& g, const Domain& d, bool grid) {
  Box b;
  for (const Component& c : d.components()) {
    const double r = g.u();
    if (r < 0.15) {
      b.push_back({c.min, c.max});  // whole component
    } else if (!c.circular) {
      const double x = value(g, grid, c.min, c.max);
      const double y = r < 0.22 ? x : value(g, grid, c.min, c.max);
      b.push_back({std::min(x, y), std::max(x, y)});
    } else {
      const double p = c.width();
      double lo = value(g, grid, c.min, c.max);
      if (lo >= c.max) lo = c.min;
      const double w = r < 0.22 ? 0.0 : value(g, grid, 0, p);
      if (w >= p) {
        b.push_back({c.min, c.max});  // a whole period is the whole circle
        continue;
      }
      double hi = lo + w;
      if (hi > c.max) hi -= p;  // through the seam: lo > hi
      if (hi == c.max && w > 0 && g.chance(0.5)) hi = c.min;
      b.push_back({lo, hi});
    }
  }
  return b;
}

// A length in [lo, hi] (an integer on the grid).
inline double length(Gen& g, bool grid, double lo, double hi) {
  return grid ? std::max(0.0, std::round(g.uni(lo, hi))) : g.uni(lo, hi);
}

// User bounds of a restriction: may reach past the domain; arcs written either way round.
// Forbidden boxes are narrow (so that they split), kept boxes wide (so that something stays).
inline std::shared_ptr<BoxRestriction> random_restriction(Gen& g,
                                                          const std::shared_ptr<const Domain>& d,
                                                          bool grid) {
  const Mode mode = g.chance(0.3) ? Mode::keep : Mode::forbid;
  const double shortest = mode == Mode::keep ? 0.3 : 0.0;
  const double longest = mode == Mode::keep ? 1.2 : 0.6;
  std::vector<std::pair<std::string, Interval>> bounds;
  for (const Component& c : d->components()) {
    if (!g.chance(0.6)) continue;
    const double w = c.width();
    const double r = g.u();
    if (!c.circular) {
      const double x = value(g, grid, c.min - w / 4, c.max);
      const double len = r < 0.08 ? 0.0 : length(g, grid, shortest * w, longest * w);
      bounds.push_back({c.name, {x, x + len}});
    } else {
      const double a = value(g, grid, c.min - w / 2, c.max + w / 2);
      const double len = r < 0.08   ? 0.0
                         : r < 0.16 ? w
                                    : std::min(w, length(g, grid, shortest * w, longest * w));
      // [a, a + len], or the same arc written through the seam as [a, a + len - P] (a > b).
      const bool seam_form = len > 0 && len < w && g.chance(0.5);
      bounds.push_back({c.name, {a, seam_form ? a + len - w : a + len}});
    }
  }
  if (bounds.empty() && g.chance(0.8)) {
    const Component& c =
        (*d)[static_cast<std::size_t>(g.integer(0, static_cast<long>(d->size()) - 1))];
    bounds.push_back({c.name, {c.min + c.width() / 4, c.min + c.width() / 2}});
  }
  return BoxRestriction::from_bounds(d, bounds, mode);
}

// ---- independent geometry -----------------------------------------------------------------------

// x reduced into [0, p).
inline double mod(double x, double p) {
  double t = std::fmod(x, p);
  if (t < 0) t += p;
  if (t >= p) t = 0;
  return t;
}

// Length of a stored interval: hi - lo on a line; on a circle the length of the arc from lo
// forward to hi (hi < lo passes through the seam, [min, max] is a whole period, lo == hi a
// point).
inline double extent(const Component& c, const Interval& v) {
  if (!c.circular || v.lo <= v.hi) return v.hi - v.lo;
  return (c.max - v.lo) + (v.hi - c.min);
}

// Length of the overlap of two closed intervals (arcs: rotate a to start at 0 and meet the two
// copies of b that can reach [0, |a|]).
inline double overlap(const Component& c, const Interval& a, const Interval& b) {
  if (!c.circular) return std::max(0.0, std::min(a.hi, b.hi) - std::max(a.lo, b.lo));
  const double p = c.width(), wa = extent(c, a), wb = extent(c, b);
  const double s = mod(b.lo - a.lo, p);
  const double first = std::max(0.0, std::min(wa, s + wb) - s);
  const double second = std::max(0.0, std::min(wa, s - p + wb));
  return first + second;
}

// x in the closed interval, with tolerance tol (exact with tol = 0).
inline bool member(const Component& c, const Interval& v, double x, double tol) {
  if (!c.circular) return v.lo - tol <= x && x <= v.hi + tol;
  const double p = c.width(), w = extent(c, v);
  if (w >= p - tol) return true;
  double t = mod(x - v.lo, p);
  if (t > p - tol) t -= p;
  return t >= -tol && t <= w + tol;
}

// x outside the closed interval by more than tol.
inline bool clearly_outside(const Component& c, const Interval& v, double x, double tol) {
  if (!c.circular) return x < v.lo - tol || x > v.hi + tol;
  const double p = c.width(), w = extent(c, v);
  if (w >= p) return false;
  const double t = mod(x - v.lo, p);
  return t > w + tol && t < p - tol;
}

// x inside the closed interval, by more than tol when tol > 0.
inline bool clearly_inside(const Component& c, const Interval& v, double x, double tol) {
  if (tol == 0) return member(c, v, x, 0);
  if (!c.circular) return v.lo + tol < x && x < v.hi - tol;
  const double p = c.width(), w = extent(c, v);
  if (w >= p) return true;
  const double t = mod(x - v.lo, p);
  return tol < t && t < w - tol;
}

// Interval b inside interval a.
inline bool inside(const Component& c, const Interval& b, const Interval& a, double tol) {
  if (!c.circular) return a.lo - tol <= b.lo && b.hi <= a.hi + tol;
  const double p = c.width(), wa = extent(c, a);
  if (wa >= p - tol) return true;
  double s = mod(b.lo - a.lo, p);
  if (s > p - tol) s -= p;
  return s >= -tol && s + extent(c, b) <= wa + tol;
}

// Closed intervals share a point (exact).
inline bool touch(const Component& c, const Interval& a, const Interval& b) {
  if (!c.circular) return a.lo <= b.hi && b.lo <= a.hi;
  const double p = c.width(), wa = extent(c, a), wb = extent(c, b);
  if (wa >= p || wb >= p) return true;
  const double s = mod(b.lo - a.lo, p);
  return s <= wa || s + wb >= p;
}

inline bool boxes_touch(const Domain& d, const Box& a, const Box& b) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!touch(d[i], a[i], b[i])) return false;
  return true;
}

// Width of the shortest arc covering all `arcs`: P minus the largest uncovered gap.
inline double covering_width(const Component& c, const std::vector<Interval>& arcs) {
  const double p = c.width();
  std::vector<std::pair<double, double>> segs;
  for (const Interval& v : arcs) {
    const double w = extent(c, v);
    if (w >= p) return p;
    const double l = mod(v.lo - c.min, p);
    if (l + w <= p) {
      segs.push_back({l, l + w});
    } else {
      segs.push_back({l, p});
      segs.push_back({0, l + w - p});
    }
  }
  std::sort(segs.begin(), segs.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& s : segs) {
    if (!merged.empty() && s.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, s.second);
    else
      merged.push_back(s);
  }
  double gap = merged.front().first + p - merged.back().second;
  for (std::size_t i = 0; i + 1 < merged.size(); ++i)
    gap = std::max(gap, merged[i + 1].first - merged[i].second);
  return p - std::max(0.0, gap);
}

// The proposal's non-degenerate components carry the volume; on a degenerate component a box
// "overlaps" a restriction when its single value lies in the restriction's closed interval.
struct Measurer {
  const Domain& d;
  std::vector<bool> full;  // components on which the proposal has positive width

  double vol(const Box& b) const {
    double v = 1;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (full[i]) v *= extent(d[i], b[i]);
    return v;
  }
  double meet(const Box& b, const Box& r) const {
    double v = 1;
    for (std::size_t i = 0; i < d.size(); ++i)
      v *= full[i] ? overlap(d[i], b[i], r[i]) : (member(d[i], r[i], b[i].lo, 0) ? 1.0 : 0.0);
    return v;
  }
};

inline const intervote::BoxList& boxes_of(const RegionPtr& r) {
  return dynamic_cast<const BoxRegion&>(*r).boxes();
}

inline std::string describe(const Domain& d, const Box& a,
                            const std::vector<std::shared_ptr<BoxRestriction>>& rs) {
  std::ostringstream os;
  os.precision(17);
  auto box = [&](const Box& b) {
    for (std::size_t i = 0; i < b.size(); ++i)
      os << (i ? " x " : "") << "[" << b[i].lo << "," << b[i].hi << "]";
  };
  os << "domain:";
  for (const Component& c : d.components())
    os << " " << c.name << (c.circular ? "(circ)" : "") << "[" << c.min << "," << c.max << "]";
  os << "\nproposal: ";
  box(a);
  for (const auto& r : rs) {
    os << "\n" << (r->mode() == Mode::keep ? "keep " : "forbid ");
    box(r->box());
  }
  return os.str();
}

// A point of b, drawn on the unrolled line (lo .. lo + extent on a circle: wrap it afterwards).
inline Point point_in(Gen& g, const Domain& d, const Box& b) {
  Point p;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Interval& v = b[i];
    p.push_back(v.degenerate() ? v.lo : g.uni(v.lo, v.lo + extent(d[i], v)));
  }
  return p;
}

inline Point wrapped(const Domain& d, Point p) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d[i].circular) p[i] = d[i].min + mod(p[i] - d[i].min, d[i].width());
  return p;
}

}  // namespace ivprop
