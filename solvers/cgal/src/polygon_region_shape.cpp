// A polygon region in plain numbers (RegionShape): its polygons with holes, vertices rounded to
// the nearest doubles, and its lower-dimensional parts.

#include "intervote/cgal/exact.hpp"

namespace intervote::cgal {

namespace {

RegionShape::Vertex vertex(const Point_2& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

RegionShape::Ring ring(const Polygon_2& p) {
  RegionShape::Ring out;
  out.reserve(p.size());
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
    out.push_back(vertex(*v));
  return out;
}

}  // namespace

RegionShape PolygonRegion::shape() const {
  RegionShape s;
  s.kind = std::string(kind());
  s.plane = {plane_->first(), plane_->second()};
  for (const Cell& c : cells_)
    for (const Polygon_with_holes_2& pwh : c.shape->polygons()) {
      RegionShape::Polygon p{ring(pwh.outer_boundary()), {}, c.rest};
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
        p.holes.push_back(ring(*h));
      s.polygons.push_back(std::move(p));
    }
  for (const Thin& t : thin_)
    s.segments.push_back({vertex(t.a), vertex(t.b), t.rest});
  return s;
}

}  // namespace intervote::cgal
