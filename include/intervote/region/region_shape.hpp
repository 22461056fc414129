#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "intervote/geometry/box.hpp"

namespace intervote {

// A region's exact representation in plain numbers, for tools that draw or export it (the io
// library turns it into JSON, intervote::draw into SVG). Each region kind fills the part that is
// its own; nothing here asks which kind a region is. Exact kinds give exact data, except that a
// polygon's vertices (exact numbers) are rounded to the nearest doubles.
struct RegionShape {
  // A box of a union ("box"), or a cell of a paving ("paved": proved inside, or boundary, i.e.
  // undecided within the paving's tolerance).
  struct Cell {
    Box box;
    bool inside = true;
  };
  // a·x <= b over the named components (indices into the domain).
  struct HalfSpace {
    std::vector<std::size_t> over;
    std::vector<double> a;
    double b = 0;
  };
  // A convex polytope: the box cut by the half-spaces ("polytope").
  struct Part {
    Box box;
    std::vector<HalfSpace> facets;
  };
  using Vertex = std::array<double, 2>;
  using Ring = std::vector<Vertex>;
  // A polygon with holes of the plane (outer ring counter-clockwise, holes clockwise), times a
  // box over the other components (whose two plane intervals span their range).
  struct Polygon {
    Ring outer;
    std::vector<Ring> holes;
    Box rest;
  };
  // A segment (a point when from == to) of the plane times a box: what a closed intersection
  // can leave of lower dimension.
  struct Segment {
    Vertex from, to;
    Box rest;
  };

  std::string kind;                    // Region::kind()
  std::vector<Cell> cells;             // "box", "paved", and the default below
  std::vector<Part> parts;             // "polytope"
  std::array<std::size_t, 2> plane{};  // "polygon": the components x < y of its plane
  std::vector<Polygon> polygons;       // "polygon"
  std::vector<Segment> segments;       // "polygon"
  // False when the kind gives no representation of its own and `cells` are its cells' hulls
  // (Region's default): an outer approximation.
  bool exact = true;
};

}  // namespace intervote
