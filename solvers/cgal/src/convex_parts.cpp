#include "convex_parts.hpp"

#include <algorithm>
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

namespace intervote::cgal::detail {

namespace {

// Only predicates on the polygon's own vertices (orientation, comparisons at a vertex's
// coordinate): no point is constructed, so the inexact-constructions kernel is exact here.
using PK = CGAL::Exact_predicates_inexact_constructions_kernel;

// a + b when it is exactly a double.
std::optional<double> exact_sum(double a, double b) {
  const double s = a + b, bv = s - a;
  if ((a - (s - bv)) + (b - bv) != 0 || !std::isfinite(s)) return std::nullopt;
  return s;
}

// a * b when it is exactly a double.
std::optional<double> exact_product(double a, double b) {
  const double p = a * b;
  if (std::fma(a, b, -p) != 0 || !std::isfinite(p)) return std::nullopt;
  if (p != 0 && std::fabs(p) < 0x1p-1000) return std::nullopt;  // near underflow: not sure
  return p;
}

// The half-plane left of the edge p -> q: (q.y - p.y) x - (q.x - p.x) y <= c, when its
// coefficients are exact.
std::optional<std::array<double, 3>> edge_line(const std::array<double, 2>& p,
                                               const std::array<double, 2>& q) {
  // An axis-parallel edge is the line y = p.y (or x = p.x) itself, whatever its length.
  if (p[1] == q[1] && p[0] != q[0]) {
    const double s = q[0] > p[0] ? -1.0 : 1.0;  // interior above when going right
    return std::array<double, 3>{0.0, s, s * p[1]};
  }
  if (p[0] == q[0] && p[1] != q[1]) {
    const double s = q[1] > p[1] ? 1.0 : -1.0;  // interior left when going up
    return std::array<double, 3>{s, 0.0, s * p[0]};
  }
  const auto a = exact_sum(q[1], -p[1]), b = exact_sum(p[0], -q[0]);
  if (!a || !b) return std::nullopt;
  const auto ax = exact_product(*a, p[0]), by = exact_product(*b, p[1]);
  if (!ax || !by) return std::nullopt;
  const auto c = exact_sum(*ax, *by);
  if (!c) return std::nullopt;
  return std::array<double, 3>{*a, *b, *c};
}

// The shifts k * P of a circular component for which [lo, hi] + kP can meet [min, max].
std::vector<double> shifts(const Component& c, double lo, double hi) {
  if (!c.circular) return {0.0};
  const double p = c.width();
  std::vector<double> out;
  const long first = static_cast<long>(std::ceil((c.min - hi) / p)) - 1;
  const long last = static_cast<long>(std::floor((c.max - lo) / p)) + 1;
  for (long k = first; k <= last; ++k) {
    const double s = static_cast<double>(k) * p;
    if (hi + s >= c.min && lo + s <= c.max) out.push_back(s);
  }
  return out;
}

// A convex part before it is placed on the band: its vertices (a copy is these shifted) and
// its edges, each a pair of vertex indices whose line bounds it (interior on the left).
struct Part {
  std::vector<std::array<double, 2>> vertices;
  std::vector<std::array<std::size_t, 2>> edges;
};

// The polygon itself as one part, when it is convex (exact orientation tests on doubles).
std::optional<Part> whole_if_convex(const std::vector<std::array<double, 2>>& ring) {
  std::vector<PK::Point_2> points;
  for (const auto& v : ring)
    points.emplace_back(v[0], v[1]);
  if (!CGAL::is_convex_2(points.begin(), points.end(), PK())) return std::nullopt;
  Part part;
  part.vertices = ring;
  for (std::size_t k = 0; k < ring.size(); ++k)
    part.edges.push_back({k, (k + 1) % ring.size()});
  return part;
}

// The polygon cut into slabs across `axis` at its vertices' coordinates: in each slab the
// polygon is the stretches between pairs of edges, each a trapezoid bounded by the slab and two
// of the polygon's own edges (no new line). Trapezoids that continue between the same two edges
// are one part. The parts lie side by side along the axis, so a region peeled by them splits
// about twice per part, where a partition by diagonals (CGAL's Partition_2, tried
// first) split every piece again.
std::vector<Part> slabs(const std::vector<std::array<double, 2>>& ring, std::size_t axis) {
  const std::size_t n = ring.size(), other = 1 - axis;
  auto point = [&](std::size_t k) {  // u along the axis, w across it
    return PK::Point_2(ring[k][axis], ring[k][other]);
  };
  std::vector<double> cuts;
  for (const auto& v : ring)
    cuts.push_back(v[axis]);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  struct Open {
    std::size_t lower, upper;  // edge k runs from ring[k] to ring[(k + 1) % n]
    double from;
  };
  std::vector<Open> open;
  std::vector<std::array<double, 4>> bounds;  // per part: from, to (along the axis)
  std::vector<std::array<std::size_t, 2>> pairs;
  const PK::Compare_y_at_x_2 compare;
  auto segment = [&](std::size_t k) { return PK::Segment_2(point(k), point((k + 1) % n)); };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double u0 = cuts[i], u1 = cuts[i + 1];
    std::vector<std::size_t> across;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = ring[k][axis], b = ring[(k + 1) % n][axis];
      if (std::min(a, b) <= u0 && std::max(a, b) >= u1) across.push_back(k);
    }
    // Edges do not cross inside the slab: compared exactly at its ends, where they may meet.
    auto below = [&](std::size_t e, std::size_t f) {
      for (double u : {u0, u1}) {
        const auto r = compare(PK::Point_2(u, 0), segment(e), segment(f));
        if (r != CGAL::EQUAL) return r == CGAL::SMALLER;
      }
      return false;
    };
    std::sort(across.begin(), across.end(), below);
    std::vector<Open> next;
    for (std::size_t j = 0; j + 1 < across.size(); j += 2) {
      const std::size_t lo = across[j], hi = across[j + 1];
      auto same = std::find_if(open.begin(), open.end(),
                               [&](const Open& o) { return o.lower == lo && o.upper == hi; });
      next.push_back({lo, hi, same != open.end() ? same->from : u0});
    }
    for (const Open& o : open)  // a pair that does not go on closes at u0
      if (std::none_of(next.begin(), next.end(),
                       [&](const Open& x) { return x.lower == o.lower && x.upper == o.upper; })) {
        bounds.push_back({o.from, u0});
        pairs.push_back({o.lower, o.upper});
      }
    open = std::move(next);
  }
  for (const Open& o : open) {
    bounds.push_back({o.from, cuts.back()});
    pairs.push_back({o.lower, o.upper});
  }
  std::vector<Part> out;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Part part;
    for (std::size_t e : pairs[k]) {
      part.vertices.push_back(ring[e]);
      part.vertices.push_back(ring[(e + 1) % n]);
      part.edges.push_back({part.vertices.size() - 2, part.vertices.size() - 1});
    }
    // The slab's two sides: axis-parallel edges through points at its ends.
    for (double u : {bounds[k][0], bounds[k][1]}) {
      std::array<double, 2> p{}, q{};
      p[axis] = q[axis] = u;
      const bool left = u == bounds[k][0];  // interior at larger u: go down the left side
      p[other] = left ? 1.0 : 0.0;
      q[other] = left ? 0.0 : 1.0;
      if (axis == 1) std::swap(p, q);  // swapping the axes mirrors the orientation
      part.vertices.push_back(p);
      part.vertices.push_back(q);
      part.edges.push_back({part.vertices.size() - 2, part.vertices.size() - 1});
    }
    out.push_back(std::move(part));
  }
  return out;
}

}  // namespace

std::optional<std::vector<linear::Polytope>> convex_parts(
    const Domain& d, const Plane& plane, const std::vector<std::array<double, 2>>& ring) {
  // A convex polygon is one part; any other is cut into slabs, across the axis that gives fewer.
  std::vector<Part> parts;
  if (std::optional<Part> whole = whole_if_convex(ring)) {
    parts.push_back(std::move(*whole));
  } else {
    std::vector<Part> across_x = slabs(ring, 0), across_y = slabs(ring, 1);
    parts = across_y.size() < across_x.size() ? std::move(across_y) : std::move(across_x);
  }
  const Component &cx = plane.x(), &cy = plane.y();
  std::vector<linear::Polytope> out;
  for (const Part& part : parts) {
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (const auto& v : part.vertices) {
      xlo = std::min(xlo, v[0]);
      xhi = std::max(xhi, v[0]);
      ylo = std::min(ylo, v[1]);
      yhi = std::max(yhi, v[1]);
    }
    for (double sx : shifts(cx, xlo, xhi))
      for (double sy : shifts(cy, ylo, yhi)) {
        std::vector<std::array<double, 2>> moved;
        for (const auto& v : part.vertices) {
          const auto x = exact_sum(v[0], sx), y = exact_sum(v[1], sy);
          if (!x || !y) return std::nullopt;
          moved.push_back({*x, *y});
        }
        linear::Polytope p;
        p.box = whole(d);
        p.over = {plane.first(), plane.second()};
        p.a = linear::Matrix(static_cast<Eigen::Index>(part.edges.size()), 2);
        p.b = linear::Vector(static_cast<Eigen::Index>(part.edges.size()));
        Eigen::Index rows = 0;
        for (const auto& [from, to] : part.edges) {
          const auto line = edge_line(moved[from], moved[to]);
          if (!line) return std::nullopt;
          if ((*line)[0] == 0 && (*line)[1] == 0) continue;  // a repeated vertex: no edge
          p.a(rows, 0) = (*line)[0];
          p.a(rows, 1) = (*line)[1];
          p.b(rows++) = (*line)[2];
        }
        p.a.conservativeResize(rows, 2);
        p.b.conservativeResize(rows);
        if (linear::simplify(d, p) && !linear::empty(d, p)) out.push_back(std::move(p));
      }
  }
  return out;
}

}  // namespace intervote::cgal::detail
