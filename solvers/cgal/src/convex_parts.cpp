#include "convex_parts.hpp"

#include <cmath>
#include <iterator>
#include <list>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

namespace intervote::cgal::detail {

namespace {

// The partition only selects diagonals between the polygon's vertices (exact predicates on
// doubles): no point is constructed, so the inexact-constructions kernel is exact here.
using PK = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Partition_traits_2<PK>;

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

}  // namespace

std::optional<std::vector<linear::Polytope>> convex_parts(
    const Domain& d, const Plane& plane, const std::vector<std::array<double, 2>>& ring) {
  std::vector<Traits::Point_2> points;
  for (const auto& v : ring)
    points.emplace_back(v[0], v[1]);
  std::list<Traits::Polygon_2> parts;
  if (points.size() <= 16)
    CGAL::optimal_convex_partition_2(points.begin(), points.end(), std::back_inserter(parts));
  else
    CGAL::approx_convex_partition_2(points.begin(), points.end(), std::back_inserter(parts));
  const Component &cx = plane.x(), &cy = plane.y();
  std::vector<linear::Polytope> out;
  for (const Traits::Polygon_2& part : parts) {
    std::vector<std::array<double, 2>> vs;
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (auto it = part.vertices_begin(); it != part.vertices_end(); ++it) {
      vs.push_back({it->x(), it->y()});
      xlo = std::min(xlo, it->x());
      xhi = std::max(xhi, it->x());
      ylo = std::min(ylo, it->y());
      yhi = std::max(yhi, it->y());
    }
    for (double sx : shifts(cx, xlo, xhi))
      for (double sy : shifts(cy, ylo, yhi)) {
        std::vector<std::array<double, 2>> moved;
        for (const auto& v : vs) {
          const auto x = exact_sum(v[0], sx), y = exact_sum(v[1], sy);
          if (!x || !y) return std::nullopt;
          moved.push_back({*x, *y});
        }
        linear::Polytope p;
        p.box = whole(d);
        p.over = {plane.first(), plane.second()};
        p.a = linear::Matrix(static_cast<Eigen::Index>(moved.size()), 2);
        p.b = linear::Vector(static_cast<Eigen::Index>(moved.size()));
        Eigen::Index rows = 0;
        for (std::size_t k = 0; k < moved.size(); ++k) {
          const auto line = edge_line(moved[k], moved[(k + 1) % moved.size()]);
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
