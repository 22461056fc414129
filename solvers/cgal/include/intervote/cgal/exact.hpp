#pragma once

// The exact side of the polygon solver: CGAL's kernel and polygon sets (kernel.hpp), the plane
// and the sets the restrictions and regions hold, complete. polygon_restriction.hpp and
// polygon_region.hpp only declare these types, so that a translation unit which does not use
// them compiles without CGAL; include this header to use plane(), set(), polygon_cells() or
// thin_parts(), and link intervote::cgal_exact (CGAL's compile options, as the library had them).

#include "intervote/cgal/kernel.hpp"
#include "intervote/cgal/plane.hpp"
#include "intervote/cgal/plane_set.hpp"
#include "intervote/cgal/polygon_region.hpp"
#include "intervote/cgal/polygon_restriction.hpp"

namespace intervote::cgal {

// A closed segment [a, b] of the plane (a point when a == b) times a box.
struct PolygonRegion::Thin {
  Point_2 a, b;
  Box rest;
};

}  // namespace intervote::cgal
