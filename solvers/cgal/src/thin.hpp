#pragma once

// Exact operations on the lower-dimensional parts of polygon regions: closed segments and points
// in the plane (a discrete proposal, or the edge where a kept set only touches the region).
// Internal to intervote::cgal.

#include <vector>

#include "intervote/cgal/plane.hpp"
#include "intervote/cgal/plane_set.hpp"

namespace intervote::cgal::detail {

// A closed segment [a, b] of the plane; a point when a == b.
struct Seg {
  Point_2 a, b;
  bool point() const { return a == b; }
};

Bounds bounds(const Seg& s);
Seg shifted(const Seg& s, const Plane::Shift& t);
Polygon_with_holes_2 shifted(const Polygon_with_holes_2& p, const Plane::Shift& t);

// s ∩ X for a closed polygon set X (segments and isolated points), and cl(s \ X). Both see X
// through the seams: a segment on the line x = min meets the parts of X that touch x = max.
void clip_in(const Seg& s, const PlaneSet& x, const Plane& plane, std::vector<Seg>& out);
void clip_out(const Seg& s, const PlaneSet& x, const Plane& plane, std::vector<Seg>& out);
// Whether any point of s lies in the interior of X (seams not seen: X must already contain
// its copies across them, as a restriction's extended set does), and whether all of s lies in
// the interior.
struct InteriorMeet {
  bool some = false, all = false;
};
InteriorMeet interior_meet(const Seg& s, const PlaneSet& x);
// The same against a closed segment or point k.
void clip_in(const Seg& s, const Seg& k, std::vector<Seg>& out);
void clip_out(const Seg& s, const Seg& k, std::vector<Seg>& out);

// Candidates for the lower-dimensional part of P ∩ F (regular closed sets): the points where
// their boundaries meet other than by crossing, within the band and across its seams. The part
// itself is cl(candidates \ (P ∩ F regularised)).
void contacts(const PlaneSet& p, const PlaneSet& f, const Plane& plane, std::vector<Seg>& out);

// Whether closed sets share a point (exact). The second argument translated by `t` if given.
bool meets(const Polygon_with_holes_2& a, const Bounds& ba, const Polygon_with_holes_2& b,
           const Bounds& bb, const Plane::Shift* t);
bool meets(const Seg& s, const Polygon_with_holes_2& p, const Bounds& bp, const Plane::Shift* t);
bool meets(const Seg& s, const Seg& k);

}  // namespace intervote::cgal::detail
