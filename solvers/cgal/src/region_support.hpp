#pragma once

// Helpers shared by the polygon region's sources. Internal to intervote::cgal.

#include <vector>

#include "intervote/cgal/exact.hpp"
#include "intervote/restriction/restriction.hpp"
#include "thin.hpp"

namespace intervote::cgal::detail {

// The plane point of a domain point, circular coordinates wrapped onto [min, max).
Point_2 plane_point(const Plane& plane, const Point& x);

// Exact hulls (rounded outward) of one polygon with holes or one thin part times its box.
Box polygon_hull(const Domain& d, const Plane& plane, const Polygon_with_holes_2& p,
                 const Box& rest);
Box thin_hull(const Domain& d, const Plane& plane, const Seg& s, const Box& rest);
// The hull of every polygon and thin part of a region.
void part_hulls(const PolygonRegion& r, std::vector<Box>& out);

// A box's part of the plane: its rectangles of positive area as one set, and its degenerate
// ones (a box is degenerate on a plane component in all its rectangles or in none).
struct PlaneParts {
  PlaneSet full;
  std::vector<Seg> flat;
};
PlaneParts plane_parts(const Plane::RectList& rs);
// Where a rectangle of positive area lies relative to a closed regular set S, exactly and
// without a Boolean operation: inside (r ⊂ S), outside (no point of r's interior in S) or
// boundary. An edge of S through r's interior separates points of S from points outside it;
// with none, r's interior lies on one side, which its centre tells.
Verdict classify(const Plane::Rect& r, const PlaneSet& s);
// The same over all the rectangles of a box: inside or outside when all of them are.
Verdict classify(const Plane::RectList& rs, const PlaneSet& s);
// The degenerate rectangles of b lie in s (closed, seen through the seams).
bool covers(const PlaneSet& s, const PlaneParts& b, const Plane& plane);
// The closed sets share a point, in the band or across a seam.
bool touches(const PlaneParts& b, const PlaneSet& s, const Plane& plane);
bool touches(const PlaneParts& b, const Seg& s, const Plane& plane);
bool touches(const Seg& s, const Seg& t, const Plane& plane);

}  // namespace intervote::cgal::detail
