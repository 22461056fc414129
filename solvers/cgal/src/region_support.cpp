#include "region_support.hpp"

#include <CGAL/intersections.h>

namespace intervote::cgal::detail {

namespace {

// A stored interval of the band: a point on the seam line x = max is the point x = min.
Interval band_interval(const Component& c, double lo, double hi) {
  if (c.circular && lo >= c.max) return {c.min, c.min};
  return {lo, hi};
}

}  // namespace

Point_2 plane_point(const Plane& plane, const Point& x) {
  return {wrap(plane.x(), x[plane.first()]), wrap(plane.y(), x[plane.second()])};
}

Box polygon_hull(const Domain&, const Plane& plane, const Polygon_with_holes_2& p,
                 const Box& rest) {
  const Bounds b = exact_bounds(p.outer_boundary());
  Box h = rest;
  h[plane.first()] = band_interval(plane.x(), b.xlo, b.xhi);
  h[plane.second()] = band_interval(plane.y(), b.ylo, b.yhi);
  return h;
}

Box thin_hull(const Domain&, const Plane& plane, const Seg& s, const Box& rest) {
  const auto ax = tight_interval(s.a.x()), bx = tight_interval(s.b.x());
  const auto ay = tight_interval(s.a.y()), by = tight_interval(s.b.y());
  Box h = rest;
  h[plane.first()] =
      band_interval(plane.x(), std::min(ax.first, bx.first), std::max(ax.second, bx.second));
  h[plane.second()] =
      band_interval(plane.y(), std::min(ay.first, by.first), std::max(ay.second, by.second));
  return h;
}

void part_hulls(const PolygonRegion& r, std::vector<Box>& out) {
  for (const PolygonRegion::Cell& c : r.polygon_cells())
    for (const Polygon_with_holes_2& p : c.shape->polygons())
      out.push_back(polygon_hull(r.domain(), r.plane(), p, c.rest));
  for (const PolygonRegion::Thin& t : r.thin_parts())
    out.push_back(thin_hull(r.domain(), r.plane(), Seg{t.a, t.b}, t.rest));
}

PlaneParts plane_parts(const Plane::RectList& rs) {
  PlaneParts out;
  std::vector<Polygon_with_holes_2> full;
  for (const Plane::Rect& r : rs) {
    if (r.degenerate()) {
      const auto [a, b] = Plane::ends(r);
      out.flat.push_back({a, b});
    } else {
      full.emplace_back(Plane::polygon(r));
    }
  }
  // The rectangles of one box are apart (cut at a seam, never touching inside the band).
  if (!full.empty()) out.full = PlaneSet::from_disjoint(std::move(full));
  return out;
}

Verdict classify(const Plane::Rect& r, const PlaneSet& s) {
  const Bounds rb{r.x.lo, r.x.hi, r.y.lo, r.y.hi};
  if (!rb.meets(s.all())) return Verdict::outside;
  const Kernel::Iso_rectangle_2 box(Point_2(r.x.lo, r.y.lo), Point_2(r.x.hi, r.y.hi));
  std::vector<Segment_2> es;
  for (std::size_t k = 0; k < s.polygons().size(); ++k) {
    if (!s.bounds()[k].meets(rb)) continue;
    const Polygon_with_holes_2& p = s.polygons()[k];
    auto crosses = [&](const Polygon_2& ring) {
      for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
        Bounds eb;
        eb.add(e->source());
        eb.add(e->target());
        if (!eb.meets(rb) || !CGAL::do_intersect(*e, box)) continue;
        const auto cut = CGAL::intersection(*e, box);
        if (!cut) continue;
        // A chord of a convex set whose midpoint is on its boundary lies on its boundary.
        if (const Segment_2* c = boost::get<Segment_2>(&*cut))
          if (box.bounded_side(CGAL::midpoint(c->source(), c->target())) == CGAL::ON_BOUNDED_SIDE)
            return true;
      }
      return false;
    };
    if (crosses(p.outer_boundary())) return Verdict::boundary;
    for (const Polygon_2& h : p.holes())
      if (crosses(h)) return Verdict::boundary;
  }
  const Point_2 centre(FT(r.x.lo) / 2 + FT(r.x.hi) / 2, FT(r.y.lo) / 2 + FT(r.y.hi) / 2);
  return s.side(centre) == CGAL::ON_POSITIVE_SIDE ? Verdict::inside : Verdict::outside;
}

Verdict classify(const Plane::RectList& rs, const PlaneSet& s) {
  bool all_in = true, all_out = true;
  for (const Plane::Rect& r : rs) {
    const Verdict v = classify(r, s);
    all_in = all_in && v == Verdict::inside;
    all_out = all_out && v == Verdict::outside;
  }
  if (all_in) return Verdict::inside;
  return all_out ? Verdict::outside : Verdict::boundary;
}

bool covers(const PlaneSet& s, const PlaneParts& b, const Plane& plane) {
  std::vector<Seg> left;
  for (const Seg& f : b.flat) {
    clip_out(f, s, plane, left);
    if (!left.empty()) return false;
  }
  return true;
}

bool touches(const PlaneParts& b, const PlaneSet& s, const Plane& plane) {
  auto any = [&](const Plane::Shift* t) {
    for (std::size_t i = 0; i < b.full.polygons().size(); ++i)
      for (std::size_t k = 0; k < s.polygons().size(); ++k)
        if (meets(b.full.polygons()[i], b.full.bounds()[i], s.polygons()[k], s.bounds()[k], t))
          return true;
    for (const Seg& f : b.flat)
      for (std::size_t k = 0; k < s.polygons().size(); ++k)
        if (meets(f, s.polygons()[k], s.bounds()[k], t)) return true;
    return false;
  };
  if (any(nullptr)) return true;
  for (const Plane::Shift& t : plane.neighbours())
    if (any(&t)) return true;
  return false;
}

bool touches(const Seg& s, const Seg& t, const Plane& plane) {
  if (meets(s, t)) return true;
  for (const Plane::Shift& sh : plane.neighbours())
    if (bounds(s).meets(bounds(t).shifted(sh.ddx, sh.ddy)) && meets(s, shifted(t, sh))) return true;
  return false;
}

bool touches(const PlaneParts& b, const Seg& s, const Plane& plane) {
  for (std::size_t i = 0; i < b.full.polygons().size(); ++i) {
    // s against the rectangle, and against its copies across the seams.
    const Seg back{s.a, s.b};
    if (meets(back, b.full.polygons()[i], b.full.bounds()[i], nullptr)) return true;
    for (const Plane::Shift& t : plane.neighbours())
      if (meets(back, b.full.polygons()[i], b.full.bounds()[i], &t)) return true;
  }
  for (const Seg& f : b.flat)
    if (touches(f, s, plane)) return true;
  return false;
}

}  // namespace intervote::cgal::detail
