// Points of polygon regions: uniform samples (through a constrained triangulation of the chosen
// polygon) and nearest points (projection onto the edges in the normalized metric).

#include <algorithm>
#include <cmath>
#include <deque>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include "intervote/cgal/exact.hpp"
#include "intervote/random.hpp"
#include "region_support.hpp"

namespace intervote::cgal {

using detail::Seg;

namespace {

// ---- triangulation of one polygon with holes ----------------------------------------------------

struct FaceInfo {
  int nesting = -1;  // 0 outside, 1 inside the outer boundary, 2 inside a hole, ...
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// The boundaries of a polygon set meet only at vertices: no constraint needs a construction.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    Kernel, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

struct Triangle {
  std::array<double, 2> a, b, c;
  double area;
};

// Faces reached from the infinite face crossing k constraints have nesting k: the polygon's
// interior is where k is odd.
void mark_nesting(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    f->info().nesting = -1;
  std::deque<std::pair<Cdt::Face_handle, int>> border{{cdt.infinite_face(), 0}};
  while (!border.empty()) {
    const auto [start, level] = border.front();
    border.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i})) {
          border.emplace_back(n, level + 1);
        } else {
          queue.push_back(n);
        }
      }
    }
  }
}

std::array<double, 2> to_double(const Point_2& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

std::vector<Triangle> triangulate(const Polygon_with_holes_2& p) {
  Cdt cdt;
  auto add_ring = [&](const Polygon_2& ring) {
    cdt.insert_constraint(ring.vertices_begin(), ring.vertices_end(), /*close=*/true);
  };
  add_ring(p.outer_boundary());
  for (const Polygon_2& h : p.holes())
    add_ring(h);
  mark_nesting(cdt);
  std::vector<Triangle> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    const Point_2 &a = f->vertex(0)->point(), &b = f->vertex(1)->point(),
                  &c = f->vertex(2)->point();
    out.push_back({to_double(a), to_double(b), to_double(c), CGAL::to_double(CGAL::area(a, b, c))});
  }
  return out;
}

// ---- helpers
// --------------------------------------------------------------------------------------

bool plane_in(const Plane& plane, const Polygon_with_holes_2& p, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return false;  // no exact number (GMP aborts)
  std::vector<Point_2> twins;
  plane.twins(Point_2(x, y), twins);
  for (const Point_2& t : twins)
    if (side(p, t) != CGAL::ON_NEGATIVE_SIDE) return true;
  return false;
}

std::size_t rest_dimension(const Plane& plane, const Box& rest) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < rest.size(); ++k)
    if (k != plane.first() && k != plane.second() && !rest[k].degenerate()) ++n;
  return n;
}

double rest_weight(const Domain& d, const Plane& plane, const Box& rest) {
  double w = 1;
  for (std::size_t k = 0; k < rest.size(); ++k)
    if (k != plane.first() && k != plane.second() && !rest[k].degenerate())
      w *= width(d[k], rest[k]);
  return w;
}

// The components off the plane drawn as BoxRegion draws them.
void draw_rest(const Domain& d, const Plane& plane, const Box& rest, Rng& rng, Point& p) {
  for (std::size_t k = 0; k < rest.size(); ++k) {
    if (k == plane.first() || k == plane.second()) continue;
    const Component& c = d[k];
    const Interval& v = rest[k];
    if (v.degenerate()) {
      p[k] = v.lo;
    } else if (c.circular) {
      p[k] = wrap(c, rng.uniform(v.lo, v.lo + width(c, v)));
    } else {
      p[k] = std::min(rng.uniform(v.lo, v.hi), v.hi);
    }
  }
}

template <class Weights>
std::size_t pick(Rng& rng, const Weights& w, double total) {
  double u = rng.uniform() * total;
  std::size_t chosen = w.size() - 1;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] <= 0) continue;
    chosen = i;
    if (u < w[i]) break;
    u -= w[i];
  }
  return chosen;
}

// ---- nearest point in the plane
// --------------------------------------------------------------------

struct PlaneNearest {
  double x = 0, y = 0, dist2 = std::numeric_limits<double>::infinity();
  bool found = false;
};

// The double points on the closed segment [a, b] nearest (tx, ty) in the metric scaled by
// 1/wx, 1/wy. An axis-aligned edge is clamped exactly (the rectangle of a box gives the box's
// own nearest point).
void project(const Point_2& pa, const Point_2& pb, double tx, double ty, double wx, double wy,
             double& qx, double& qy) {
  const auto a = to_double(pa), b = to_double(pb);
  if (pa.x() == pb.x()) {
    qx = a[0];
    qy = std::clamp(ty, std::min(a[1], b[1]), std::max(a[1], b[1]));
    return;
  }
  if (pa.y() == pb.y()) {
    qy = a[1];
    qx = std::clamp(tx, std::min(a[0], b[0]), std::max(a[0], b[0]));
    return;
  }
  const double ux = (tx - a[0]) / wx, uy = (ty - a[1]) / wy;
  const double vx = (b[0] - a[0]) / wx, vy = (b[1] - a[1]) / wy;
  // An edge shorter than rounding (its squared length underflows): its first end.
  const double length2 = vx * vx + vy * vy;
  const double t = length2 > 0 ? std::clamp((ux * vx + uy * vy) / length2, 0.0, 1.0) : 0.0;
  qx = t == 1.0 ? b[0] : a[0] + t * (b[0] - a[0]);
  qy = t == 1.0 ? b[1] : a[1] + t * (b[1] - a[1]);
}

// A double point of the polygon near (qx, qy), which lies on or next to edge [a, b]: the point
// itself when it is in the closed polygon, else nudged across the edge into it.
bool repair(const Plane& plane, const Polygon_with_holes_2& p, const Point_2& pa, const Point_2& pb,
            double& qx, double& qy) {
  if (plane_in(plane, p, qx, qy)) return true;
  const auto a = to_double(pa), b = to_double(pb);
  // Rings run with the set on their left (outer counter-clockwise, holes clockwise).
  double nx = -(b[1] - a[1]), ny = b[0] - a[0];
  const double len = std::hypot(nx, ny);
  if (!(len > 0)) return false;
  nx /= len;
  ny /= len;
  const double mx = (a[0] + b[0]) / 2 + nx * len * 1e-3, my = (a[1] + b[1]) / 2 + ny * len * 1e-3;
  const double scale = std::max({std::fabs(qx), std::fabs(qy), len}) * 0x1p-52;
  for (int m = 0; m <= 40; ++m) {
    const double h = scale * std::ldexp(1.0, m);
    const double cx[] = {qx + nx * h, qx + (mx - qx) * std::min(1.0, h / len)};
    const double cy[] = {qy + ny * h, qy + (my - qy) * std::min(1.0, h / len)};
    for (int k = 0; k < 2; ++k)
      if (plane_in(plane, p, cx[k], cy[k])) {
        qx = cx[k];
        qy = cy[k];
        return true;
      }
  }
  return false;
}

void nearest_in(const Plane& plane, const PlaneSet& s, double tx, double ty, PlaneNearest& best) {
  const double wx = plane.x().width(), wy = plane.y().width();
  for (const Polygon_with_holes_2& p : s.polygons())
    if (plane_in(plane, p, tx, ty)) {
      best = {tx, ty, 0.0, true};
      return;
    }
  const int kx = plane.x().circular ? 1 : 0, ky = plane.y().circular ? 1 : 0;
  struct Candidate {
    double x, y, dist2;
    const Polygon_with_holes_2* p;
    Point_2 a, b;
  };
  std::vector<Candidate> cands;
  auto consider = [&](const Polygon_with_holes_2& p, const Polygon_2& ring) {
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e)
      for (int i = -kx; i <= kx; ++i)
        for (int j = -ky; j <= ky; ++j) {
          const double cx = tx + i * wx, cy = ty + j * wy;
          double qx = 0, qy = 0;
          project(e->source(), e->target(), cx, cy, wx, wy, qx, qy);
          const double dx = (qx - cx) / wx, dy = (qy - cy) / wy;
          cands.push_back({qx, qy, dx * dx + dy * dy, &p, e->source(), e->target()});
        }
  };
  for (const Polygon_with_holes_2& p : s.polygons()) {
    consider(p, p.outer_boundary());
    for (const Polygon_2& h : p.holes())
      consider(p, h);
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const Candidate& u, const Candidate& v) { return u.dist2 < v.dist2; });
  for (Candidate& c : cands) {
    if (c.dist2 >= best.dist2) return;
    if (!repair(plane, *c.p, c.a, c.b, c.x, c.y)) continue;
    best = {c.x, c.y, c.dist2, true};
    return;
  }
  // No candidate could be moved into its polygon: a sliver thinner than rounding, which may
  // hold no double point at all. Nothing is found rather than a point outside the set.
}

}  // namespace

std::optional<Point> PolygonRegion::sample(Rng& rng) const {
  if (empty()) return std::nullopt;
  const Domain& d = domain();
  // Uniform over the atoms of highest dimension, by their measure in that dimension.
  struct Choice {
    std::size_t cell, index;  // cell == npos: a thin part
    std::size_t dim;
    double weight;
  };
  constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::vector<Choice> choices;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const double rw = rest_weight(d, *plane_, cells_[c].rest);
    const std::size_t dim = 2 + rest_dimension(*plane_, cells_[c].rest);
    for (std::size_t k = 0; k < cells_[c].shape->polygons().size(); ++k) {
      const Polygon_with_holes_2& p = cells_[c].shape->polygons()[k];
      FT area = p.outer_boundary().area();
      for (const Polygon_2& h : p.holes())
        area += h.area();
      choices.push_back({c, k, dim, CGAL::to_double(area) * rw});
    }
  }
  for (std::size_t t = 0; t < thin_.size(); ++t) {
    const Thin& th = thin_[t];
    const auto a = to_double(th.a), b = to_double(th.b);
    const bool point = th.a == th.b;
    const double len = point ? 1.0 : std::hypot(b[0] - a[0], b[1] - a[1]);
    choices.push_back({npos, t, (point ? 0 : 1) + rest_dimension(*plane_, th.rest),
                       len * rest_weight(d, *plane_, th.rest)});
  }
  std::size_t top = 0;
  for (const Choice& c : choices)
    top = std::max(top, c.dim);
  std::vector<double> w;
  double total = 0;
  for (const Choice& c : choices) {
    w.push_back(c.dim == top ? c.weight : 0.0);
    total += w.back();
  }
  const Choice& chosen = choices[pick(rng, w, total)];
  Point p(d.size(), 0.0);
  const std::size_t i = plane_->first(), j = plane_->second();
  if (chosen.cell == npos) {
    const Thin& th = thin_[chosen.index];
    const auto a = to_double(th.a), b = to_double(th.b);
    const double u = rng.uniform();
    p[i] = th.a.x() == th.b.x() ? a[0] : a[0] + u * (b[0] - a[0]);
    p[j] = th.a.y() == th.b.y() ? a[1] : a[1] + u * (b[1] - a[1]);
    draw_rest(d, *plane_, th.rest, rng, p);
    // A slanted segment holds few double points: rounding may put p off it.
    return contains(p) ? std::optional<Point>(p) : nearest(p);
  }
  const Cell& cell = cells_[chosen.cell];
  const Polygon_with_holes_2& poly = cell.shape->polygons()[chosen.index];
  const std::vector<Triangle> tris = triangulate(poly);
  std::vector<double> tw;
  double tt = 0;
  for (const Triangle& t : tris) {
    tw.push_back(t.area);
    tt += t.area;
  }
  const Triangle& t = tris[pick(rng, tw, tt)];
  // A uniform point of the triangle; rounding may put it a hair outside: draw again (a few
  // times), then take the triangle's centroid.
  bool inside = false;
  for (int attempt = 0; attempt < 16 && !inside; ++attempt) {
    double r1 = rng.uniform(), r2 = rng.uniform();
    if (r1 + r2 > 1) {
      r1 = 1 - r1;
      r2 = 1 - r2;
    }
    p[i] = t.a[0] + r1 * (t.b[0] - t.a[0]) + r2 * (t.c[0] - t.a[0]);
    p[j] = t.a[1] + r1 * (t.b[1] - t.a[1]) + r2 * (t.c[1] - t.a[1]);
    inside = plane_in(*plane_, poly, p[i], p[j]);
  }
  if (!inside) {
    p[i] = (t.a[0] + t.b[0] + t.c[0]) / 3;
    p[j] = (t.a[1] + t.b[1] + t.c[1]) / 3;
  }
  p[i] = wrap(plane_->x(), p[i]);
  p[j] = wrap(plane_->y(), p[j]);
  draw_rest(d, *plane_, cell.rest, rng, p);
  if (!inside && !contains(p)) return nearest(p);
  return p;
}

std::optional<Point> PolygonRegion::nearest(const Point& x) const {
  if (empty()) return std::nullopt;
  const Domain& d = domain();
  const std::size_t i = plane_->first(), j = plane_->second();
  const double tx = wrap(plane_->x(), x[i]), ty = wrap(plane_->y(), x[j]);
  std::optional<Point> best;
  double best_d = 0;
  // Only points the region holds: a point rounded off a sliver or a slanted segment is not one.
  auto offer = [&](Point p) {
    p[i] = wrap(plane_->x(), p[i]);
    p[j] = wrap(plane_->y(), p[j]);
    if (!contains(p)) return;
    const double dist = normalized_distance(d, p, x);
    if (!best || dist < best_d) {
      best = std::move(p);
      best_d = dist;
    }
  };
  for (const Cell& c : cells_) {
    PlaneNearest q;
    nearest_in(*plane_, *c.shape, tx, ty, q);
    if (!q.found) continue;
    Point p = intervote::nearest(d, c.rest, x);
    p[i] = q.x;
    p[j] = q.y;
    offer(std::move(p));
  }
  for (const Thin& t : thin_) {
    Point p = intervote::nearest(d, t.rest, x);
    const double wx = plane_->x().width(), wy = plane_->y().width();
    double bx = 0, by = 0, bd = std::numeric_limits<double>::infinity();
    const int kx = plane_->x().circular ? 1 : 0, ky = plane_->y().circular ? 1 : 0;
    for (int a = -kx; a <= kx; ++a)
      for (int b = -ky; b <= ky; ++b) {
        const double cx = tx + a * wx, cy = ty + b * wy;
        double qx = 0, qy = 0;
        if (t.a == t.b) {
          qx = CGAL::to_double(t.a.x());
          qy = CGAL::to_double(t.a.y());
        } else {
          project(t.a, t.b, cx, cy, wx, wy, qx, qy);
        }
        const double dx = (qx - cx) / wx, dy = (qy - cy) / wy;
        if (dx * dx + dy * dy < bd) {
          bd = dx * dx + dy * dy;
          bx = qx;
          by = qy;
        }
      }
    p[i] = bx;
    p[j] = by;
    offer(p);
    // The projection rounded off a slanted segment: its ends, when they are doubles.
    for (const Point_2* e : {&t.a, &t.b}) {
      const auto q = to_double(*e);
      p[i] = q[0];
      p[j] = q[1];
      offer(p);
    }
  }
  return best;
}

}  // namespace intervote::cgal
