#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"

namespace intervote::nlopt {

// Plain polygons, for a polygon solver (CGAL's Polygon_with_holes_2) to read.
using Vertex = std::array<double, 2>;  // (x_i, x_j)
using Ring = std::vector<Vertex>;      // no repeated closing vertex
struct Polygon {
  Ring outer;               // counter-clockwise
  std::vector<Ring> holes;  // clockwise, each inside `outer`
};

// The part of box b that restriction r admits, over components (i, j), as polygons with holes:
// marching squares on a grid of ceil(1 / tolerance) cells along each of the two components
// (tolerance is relative to the box's widths, clamped to [1/4096, 1]: 1/128 gives 128 x 128
// cells), the boundary's crossing of each grid edge located by bisection, saddle cells resolved
// by the cell centre.
//
// What the tolerance guarantees:
//   - a grid corner lies in the polygons exactly when r admits it;
//   - a vertex on the box's border is exact; every other vertex lies on a grid edge, within
//     2^-20 of that edge's length of a point where admission changes along the edge;
//   - where the boundary crosses each edge of a cell at most once (a boundary the grid
//     resolves), the polygons' boundary in that cell is a chord of it: within one cell
//     (tolerance x width on each component) of the true boundary.
// Features smaller than a cell (slivers, small islands or holes) may be lost or merged, so the
// area is reproduced to about (boundary length) x (cell size). Rings are simple, pairwise
// disjoint, without collinear vertices along grid lines.
//
// Other components: r may only read i, j and components on which b is degenerate (they are
// held at that value); otherwise InputError. Both b_i and b_j need positive width. On a
// circular component coordinates run along the arc from b's lower end, unwrapped: an arc
// [350, 10] gives coordinates in [350, 370] (subtract the period past max to get angles).
std::vector<Polygon> polygonise(const PredicateRestriction& r, std::size_t i, std::size_t j,
                                const Box& b, double tolerance = 1.0 / 128);

// Area enclosed (outer rings minus holes).
double area(const std::vector<Polygon>& polygons);
// Even-odd membership of a point in the polygons.
bool contains(const std::vector<Polygon>& polygons, const Vertex& p);

}  // namespace intervote::nlopt
