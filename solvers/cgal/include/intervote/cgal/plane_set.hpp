#pragma once

#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "intervote/cgal/kernel.hpp"

namespace intervote::cgal {

// A box of doubles in the plane that contains an exact set (bounds rounded outward). Empty when
// xlo > xhi.
struct Bounds {
  double xlo = std::numeric_limits<double>::infinity();
  double xhi = -std::numeric_limits<double>::infinity();
  double ylo = std::numeric_limits<double>::infinity();
  double yhi = -std::numeric_limits<double>::infinity();

  bool empty() const { return xlo > xhi; }
  void add(const Bounds& b);
  // Adds the interval approximation of p (cheap; contains p).
  void add(const Point_2& p);
  // Whether the two closed boxes share a point (false means the exact sets cannot touch).
  bool meets(const Bounds& b) const {
    return xlo <= b.xhi && b.xlo <= xhi && ylo <= b.yhi && b.ylo <= yhi;
  }
  Bounds shifted(double dx, double dy) const;
};

// The tightest double interval around an exact number (forces its exact value when the lazy
// approximation is wider than that).
std::pair<double, double> tight_interval(const FT& v);
// Outward-rounded exact bounding box of a polygon (only the extreme vertices are refined).
Bounds exact_bounds(const Polygon_2& p);

// A closed regular set in the plane: a CGAL polygon set with its polygons with holes and their
// bounding boxes at hand (outer boundaries counter-clockwise, holes clockwise). Immutable: the
// cached polygons always describe the set. The polygon set is held by pointer because CGAL's
// polygon sets have no move constructor (a "move" copies the whole arrangement).
//
// Threads: a PlaneSet may be shared. CGAL's overlay writes sweep indices into the arrangements
// it reads, so the Booleans below lock their operands (a restriction's set is the operand of
// every decision's Booleans); segments' supporting lines, cached by CGAL on first use, are
// computed when the set is built.
class PlaneSet {
 public:
  PlaneSet() = default;
  explicit PlaneSet(std::unique_ptr<Polygon_set_2> set);
  explicit PlaneSet(const Polygon_2& p);
  // From polygons with holes whose interiors are disjoint and that share no edge (they may share
  // vertices): inserted, not joined, which is much cheaper.
  static PlaneSet from_disjoint(std::vector<Polygon_with_holes_2> polygons);
  // Regularised Booleans, built in place (the operands locked while they are read).
  static PlaneSet intersection(const PlaneSet& a, const PlaneSet& b);
  static PlaneSet difference(const PlaneSet& a, const PlaneSet& b);
  static PlaneSet join(const PlaneSet& a, const PlaneSet& b);

  // The polygon set. Not to be passed to a CGAL operation while another thread may use it: go
  // through the Booleans here.
  const Polygon_set_2& set() const;
  const std::vector<Polygon_with_holes_2>& polygons() const { return polygons_; }
  // Approximate outward bounds of each polygon, and of all of them.
  const std::vector<Bounds>& bounds() const { return bounds_; }
  const Bounds& all() const { return all_; }
  bool empty() const { return polygons_.empty(); }
  FT area() const;
  // Interior (ON_POSITIVE_SIDE), boundary or outside (ON_NEGATIVE_SIDE), exactly.
  CGAL::Oriented_side side(const Point_2& p) const;

 private:
  void index();

  std::unique_ptr<Polygon_set_2> set_;  // null: the empty set
  std::unique_ptr<std::mutex> in_use_ = std::make_unique<std::mutex>();
  std::vector<Polygon_with_holes_2> polygons_;
  std::vector<Bounds> bounds_;
  Bounds all_;
};

// Where p lies relative to one closed polygon with holes (exact).
CGAL::Oriented_side side(const Polygon_with_holes_2& pwh, const Point_2& p);

}  // namespace intervote::cgal
