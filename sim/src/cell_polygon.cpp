#include "intervote/sim/cell_polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <span>

#include "intervote/sim/behaviors.hpp"

namespace intervote::sim {

namespace {

constexpr double kHeadingStep = 0x1p-12;  // degrees
constexpr double kSpeedStep = 0x1p-20;
constexpr std::size_t kMaxEdges = 256;
constexpr double kRad = std::numbers::pi / 180;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One side's crossing distance along the ray and its slope per degree of heading.
struct Term {
  double value = 0;
  double slope = 0;
};

// Where the ray from p along heading h enters and leaves the closed cell: the slabs' method,
// `in` the largest entry (and 0: p may lie on the cell's boundary), `out` the smallest exit.
// `in_slope` brackets the entry's slope (left and right derivatives: ties give both sides),
// and so for `out`.
struct Crossing {
  double in = 0, out = kInf;
  double in_slope_lo = 0, in_slope_hi = 0;
  double out_slope_lo = 0, out_slope_hi = 0;
};

Crossing cross(Vec2 p, Cell c, double h) {
  const double ux = std::sin(h * kRad), uy = std::cos(h * kRad);
  // Along x the distance to the side at X is (X - px) / ux, its slope -(X - px) uy / ux^2 per
  // radian; along y, (Y - py) / uy and (Y - py) ux / uy^2.
  auto term = [](double gap, double u, double du) {
    return Term{gap / u, -gap * du / (u * u) * kRad};
  };
  // Entries: 0 and one per slab the ray crosses; exits: one per such slab.
  std::array<Term, 3> entry_terms{Term{0, 0}};
  std::array<Term, 2> exit_terms{};
  std::size_t crossed = 0;
  auto slab = [&](double lo, double width, double pos, double u, double du) {
    if (u == 0) return;  // parallel: the slab holds p (the heading is in the sector) or misses
    const double first = u > 0 ? lo - pos : lo + width - pos;
    const double second = u > 0 ? lo + width - pos : lo - pos;
    entry_terms[1 + crossed] = term(first, u, du);
    exit_terms[crossed++] = term(second, u, du);
  };
  slab(c.x, 1, p.x, ux, uy);
  slab(c.y, 1, p.y, uy, -ux);
  const std::span<const Term> entries(entry_terms.data(), 1 + crossed);
  const std::span<const Term> exits(exit_terms.data(), crossed);
  Crossing x;
  x.in = -kInf;
  for (const Term& t : entries)
    x.in = std::max(x.in, t.value);
  for (const Term& t : exits)
    x.out = std::min(x.out, t.value);
  // Terms within rounding of the extreme are tied: the one-sided slopes are theirs.
  auto tied = [](double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(b)); };
  x.in_slope_lo = x.out_slope_lo = kInf;
  x.in_slope_hi = x.out_slope_hi = -kInf;
  for (const Term& t : entries)
    if (tied(t.value, x.in)) {
      x.in_slope_lo = std::min(x.in_slope_lo, t.slope);
      x.in_slope_hi = std::max(x.in_slope_hi, t.slope);
    }
  for (const Term& t : exits)
    if (tied(t.value, x.out)) {
      x.out_slope_lo = std::min(x.out_slope_lo, t.slope);
      x.out_slope_hi = std::max(x.out_slope_hi, t.slope);
    }
  if (exits.empty()) x.out_slope_lo = x.out_slope_hi = 0;
  // At the sector's ends the ray grazes a corner; rounding may make it miss by a hair.
  if (x.in > x.out) std::swap(x.in, x.out);
  return x;
}

double down(double v, double step) {
  return std::floor(v / step) * step;
}
double up(double v, double step) {
  return std::ceil(v / step) * step;
}

}  // namespace

CellPolygon cell_polygon(Vec2 p, Cell c) {
  const ObstacleView view = view_obstacle(p, c);
  const double lo = view.sector_lo, hi = view.sector_hi;
  // The corners' bearings, unrolled from lo: out(h) is convex between them.
  std::vector<double> corners;
  for (int dx = 0; dx <= 1; ++dx)
    for (int dy = 0; dy <= 1; ++dy) {
      const Vec2 q{static_cast<double>(c.x + dx), static_cast<double>(c.y + dy)};
      if (q.x == p.x && q.y == p.y) continue;
      double b = bearing(p, q) - lo;
      b -= 360 * std::floor(b / 360);
      if (b > 180) b -= 360;  // a corner at the sector's lower end may round just below it
      corners.push_back(lo + b);
    }
  // At the sector's ends the ray is a supporting line of the cell: it meets it in a corner or
  // along a side, and the exact ray of the bound may miss by rounding (cos 270° is not 0). The
  // ends take the crossing a hair inside the sector, widened to the corners on the bound.
  constexpr double kHair = 1e-9;  // degrees
  const Crossing first = cross(p, c, lo + kHair), last = cross(p, c, hi - kHair);
  auto widen = [&](Crossing x, double bound) {
    for (int dx = 0; dx <= 1; ++dx)
      for (int dy = 0; dy <= 1; ++dy) {
        const Vec2 q{static_cast<double>(c.x + dx), static_cast<double>(c.y + dy)};
        const double d = distance(p, q);
        if (d == 0) {
          x.in = 0;  // p is this corner
          continue;
        }
        if (std::abs(relative_bearing(bearing(p, q), bound)) > kHair) continue;
        x.in = std::min(x.in, d);
        x.out = std::max(x.out, d);
      }
    if (in_closed_cell(p, c)) x.in = 0;
    return x;
  };
  const Crossing at_lo = widen(first, lo), at_hi = widen(last, hi);
  auto at = [&](double h) {
    if (h <= lo + kHair) return at_lo;
    if (h >= hi - kHair) return at_hi;
    return cross(p, c, h);
  };

  // An edge [a, b] of headings and what it asks of its two vertices: the lower chain's go
  // `lower` below in(); the upper chain's `raise` above out() and at least to `floor`.
  struct Edge {
    double a, b;
    double lower = 0;
    double raise = 0;
    double floor = -kInf;
    double gap = 0;  // how far the polygon may stray from the set on this edge
  };
  auto edge = [&](double a, double b) {
    Edge e{a, b};
    const Crossing ca = at(a), cb = at(b);
    const double ea = std::clamp(a, lo + kHair, hi - kHair);
    const double eb = std::clamp(b, lo + kHair, hi - kHair);
    // Where the edge starts or ends outside the sector its chords are taken from there, which
    // tilts them by at most the change over the edge times the overhang's share.
    const double share = ((ea - a) + (b - eb)) / (b - a);
    // in() is convex on [ea, eb]: its chord lies at most (eb - ea)(slope(eb-) - slope(ea+)) / 4
    // above it.
    e.lower = (eb - ea) * std::max(0.0, cb.in_slope_hi - ca.in_slope_lo) / 4 +
              std::abs(cb.in - ca.in) * share;
    // out() is convex between corners, its chord above it; on an edge spanning a corner out()
    // may peak at the corner, so the chain goes over the largest of the three.
    e.raise = std::abs(cb.out - ca.out) * share;
    const double chord_gap = (eb - ea) * std::max(0.0, cb.out_slope_hi - ca.out_slope_lo) / 4;
    double loose = chord_gap;
    int spanned = 0;
    for (double q : corners)
      if (q > ea && q < eb) {
        ++spanned;
        e.floor = std::max({e.floor, ca.out, cb.out, cross(p, c, q).out});
      }
    if (spanned == 1) {
      // How far the chain may lie above out(): out() is convex on each side of the corner, so
      // it stays above the tangents at the edge's ends over the whole edge.
      const double w = eb - ea;
      const double least = std::min(ca.out - std::max(0.0, -ca.out_slope_lo) * w,
                                    cb.out - std::max(0.0, cb.out_slope_hi) * w);
      loose = e.floor - least;
    } else if (spanned > 1) {
      loose = kInf;  // refined until each edge spans at most one corner
    }
    e.gap = std::max(e.lower, loose + e.raise);
    return e;
  };

  const double t0 = down(lo - 1e-9, kHeadingStep), tm = up(hi + 1e-9, kHeadingStep);
  // Refine the edge with the largest gap, halving it on the heading grid.
  auto worse = [](const Edge& x, const Edge& y) {
    return x.gap != y.gap ? x.gap > y.gap : x.a < y.a;
  };
  std::set<Edge, decltype(worse)> queue(worse);
  std::vector<double> cuts{t0, tm};
  for (double q : corners)  // start at the corners: out()'s kinks fall on vertices there
    if (q > t0 && q < tm) cuts.push_back(down(q, kHeadingStep));
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    queue.insert(edge(cuts[i], cuts[i + 1]));
  while (queue.size() < kMaxEdges && queue.begin()->gap > kCellPolygonTolerance) {
    const Edge e = *queue.begin();
    const double mid = down((e.a + e.b) / 2, kHeadingStep);
    if (mid <= e.a) break;  // one grid step: nothing finer to cut
    queue.erase(queue.begin());
    queue.insert(edge(e.a, mid));
    queue.insert(edge(mid, e.b));
  }

  std::vector<Edge> edges(queue.begin(), queue.end());
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.a < y.a; });
  CellPolygon out;
  for (const Edge& e : edges)
    out.gap = std::max(out.gap, e.gap);
  // A vertex serves its two edges: it goes as far as the more demanding one asks. Rounding
  // errors of the sines and quotients are far below the speed grid's step, which is added.
  const std::size_t n = edges.size();
  std::vector<double> heading(n + 1), lower(n + 1), upper(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    heading[j] = j < n ? edges[j].a : edges[n - 1].b;
    const Crossing x = at(heading[j]);
    double below = 0, above = x.out;
    for (std::size_t k : {j - 1, j})
      if (k < n) {
        below = std::max(below, edges[k].lower);
        above = std::max({above, x.out + edges[k].raise, edges[k].floor + edges[k].raise});
      }
    lower[j] = down(x.in - below - kSpeedStep, kSpeedStep);
    upper[j] = up(above + kSpeedStep, kSpeedStep);
  }
  for (std::size_t j = 0; j <= n; ++j)
    out.vertices.push_back({upper[j], heading[j]});
  for (std::size_t j = n + 1; j-- > 0;)
    out.vertices.push_back({lower[j], heading[j]});
  return out;
}

}  // namespace intervote::sim
