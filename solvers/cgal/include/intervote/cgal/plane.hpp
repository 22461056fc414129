#pragma once

#include <cstddef>
#include <vector>

#include "intervote/detail/small_vector.hpp"

#include "intervote/cgal/kernel.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/geometry/domain.hpp"

namespace intervote::cgal {

// The plane of two components of a domain (first < second) in which polygon sets live. A
// circular component is cut at its seam: sets lie in the band [min, max] of that axis, and the
// lines x = min and x = max are one line, so sets touching them touch each other.
class Plane {
 public:
  Plane(const Domain& d, std::size_t first, std::size_t second);

  std::size_t first() const { return first_; }
  std::size_t second() const { return second_; }
  const Component& x() const { return x_; }
  const Component& y() const { return y_; }

  // A translation by whole periods (on circular axes), exact and as doubles.
  struct Shift {
    FT dx, dy;
    double ddx, ddy;
  };
  // The translations by one period that bring a copy of the band next to it (1, 3 or 8 of
  // them on one or two circular axes, none on two linear ones): a set touches another across a
  // seam exactly when it meets one of these copies of it.
  const std::vector<Shift>& neighbours() const { return neighbours_; }

  // p first, then the points the seams identify it with (the twin of (min, y) is (max, y)).
  void twins(const Point_2& p, std::vector<Point_2>& out) const;
  // The plane coordinates of a point of the domain.
  Point_2 point(const Point& x) const { return {x[first_], x[second_]}; }

  // A stored interval on one axis as parts of the band: on a circle an arc through the seam
  // ([350, 10]) is cut into [350, 360] and [0, 10]. Bounds are the stored values.
  static void cut(const Component& c, const Interval& v, IntervalList& out);

  // An axis-aligned rectangle of the band, possibly degenerate (a segment or a point).
  struct Rect {
    Interval x, y;
    bool degenerate() const { return x.degenerate() || y.degenerate(); }
  };
  using RectList = boost::container::static_vector<Rect, 4>;
  // The rectangles of box b's intervals on the plane (up to 4 when both arcs cross a seam).
  void rectangles(const Box& b, RectList& out) const;
  // The counter-clockwise polygon of a non-degenerate rectangle.
  static Polygon_2 polygon(const Rect& r);
  // The two ends of a degenerate rectangle (equal for a point).
  static std::pair<Point_2, Point_2> ends(const Rect& r);
  // Whether a rectangle covers the whole band on both axes.
  bool whole(const Rect& r) const;

  // b with the plane's two components set to their whole range: the box over the other
  // components that a cell of a polygon region carries.
  Box rest(const Box& b) const;

 private:
  std::size_t first_, second_;
  Component x_, y_;
  std::vector<Shift> neighbours_;
};

}  // namespace intervote::cgal
