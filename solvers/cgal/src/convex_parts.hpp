#pragma once

#include <array>
#include <optional>
#include <vector>

#include "intervote/cgal/plane.hpp"
#include "intervote/linear/polytope.hpp"

namespace intervote::cgal::detail {

// A simple polygon (vertices in the plane's order, counter-clockwise, doubles) as convex
// polytopes of the domain: a convex partition of it (CGAL's Partition_2, diagonals between its
// own vertices), each part's copies by whole periods onto the band of a circular component,
// each copy the half-planes of its edges. nullopt when some edge's line has no exact double
// coefficients (then the polygon stays a Polygon_set_2).
std::optional<std::vector<linear::Polytope>> convex_parts(
    const Domain& d, const Plane& plane, const std::vector<std::array<double, 2>>& ring);

}  // namespace intervote::cgal::detail
