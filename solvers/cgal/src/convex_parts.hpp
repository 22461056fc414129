#pragma once

#include <array>
#include <optional>
#include <vector>

#include "intervote/cgal/plane.hpp"
#include "intervote/linear/polytope.hpp"

namespace intervote::cgal::detail {

// A simple polygon (vertices in the plane's order, counter-clockwise, doubles) as convex
// polytopes of the domain: the polygon itself when it is convex, else its slabs across one axis
// (cut at its vertices' coordinates, each part bounded by two of its own edges and the slab:
// the parts lie side by side, so peeling a region by them does not split every piece again,
// as a partition by diagonals does); each part's copies by whole periods onto the band of a
// circular component, each copy the half-planes of its edges. nullopt when some edge's line
// has no exact double coefficients (then the polygon stays a Polygon_set_2).
std::optional<std::vector<linear::Polytope>> convex_parts(
    const Domain& d, const Plane& plane, const std::vector<std::array<double, 2>>& ring);

}  // namespace intervote::cgal::detail
