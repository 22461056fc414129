#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "intervote/detail/small_vector.hpp"
#include "intervote/linear/polytope.hpp"

namespace intervote::linear::detail {

// A line a x + b y <= c of the plane of a polytope's two coupled components.
struct Line {
  double a, b, c;
};

// Where the vertex of lines i and j (not parallel) lies against l: -1 inside (a x + b y < c),
// 0 on l, 1 beyond. Exact: the sign of a 3 x 3 determinant of doubles, filtered, with exact
// rational arithmetic when the filter cannot tell.
int side(const Line& l, const Line& i, const Line& j);

// A polytope over one or two coupled components as its convex polygon (one component: a
// segment of the plane of it and a phantom component pinned at 0): the box clipped by each facet in
// turn (Sutherland-Hodgman), every vertex the intersection of two of the lines, so that each test
// is one exact sign. The polygon may be degenerate (a segment or a point, vertices repeated)
// or empty. What emptiness, hulls, strict tests and areas of two-component polytopes use
// instead of a linear program.
class Polygon2 {
 public:
  explicit Polygon2(const Polytope& p);

  bool empty() const { return vertices_.empty(); }
  // Whether some vertex lies strictly beyond l (some point of the polygon does).
  bool beyond(const Line& l) const;
  // Keeps the closed side a x + b y <= c of l.
  void clip(const Line& l);
  // The tight double bounds of the polygon on its first (k = 0) or second coordinate: the
  // least double >= every vertex's coordinate (hi) and the greatest <= every one (lo).
  Interval bounds(int k) const;
  // The area, in double precision.
  double area() const;
  // The vertices as the two lines meeting at each, in counter-clockwise order.
  void vertex_lines(std::vector<std::pair<Line, Line>>& out) const;
  // The vertices, approximately (doubles), in counter-clockwise order.
  void approximate(boost::container::small_vector<std::pair<double, double>, 8>& out) const;

 private:
  struct Vertex {
    std::uint16_t i, j;  // the two lines meeting there
    std::uint16_t edge;  // the line of the edge to the next vertex
  };
  boost::container::small_vector<Line, 12> lines_;
  boost::container::small_vector<Vertex, 8> vertices_;
};

}  // namespace intervote::linear::detail
