#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "intervote/detail/small_vector.hpp"
#include "intervote/geometry/box.hpp"

namespace intervote::linear {

// Facet coefficients, one row per facet, one column per component of `over`.
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;

// A closed convex polytope of the action space: a box intersected with facets `a x <= b` over
// some of the components (H-representation). Every coefficient and bound is a double as the
// user wrote it or a bound of a box, never computed, so membership, emptiness and hulls are
// decided exactly (the facets of a difference are the facets of its operands, negated).
//
// Invariants kept by the operations below: `over` is increasing and names every component a
// facet uses (a facet is a row of `a`, its columns in the order of `over`); on those
// components the box's intervals read the representative of a circular component in [min,
// max] (lo <= hi: the band, cut at the seam); no facet is all zeros. On the other components
// the box may hold an arc through the seam, as in the core's boxes.
struct Polytope {
  Box box;
  std::vector<std::size_t> over;
  Matrix a;
  Vector b;

  std::size_t facets() const { return static_cast<std::size_t>(b.size()); }
  // A polytope without facets is its box.
  bool is_box() const { return b.size() == 0; }
};

// The few convex parts one operation yields; most results have one or two.
using PolytopeList = boost::container::small_vector<Polytope, 2>;

// A box as a polytope (no facets).
Polytope from_box(const Box& b);

// Exact clean-up: folds facets over one component whose bound is a double (b / a exact) into
// the box, drops facets the box satisfies everywhere and the components no facet uses. False
// when a facet excludes the whole box (p is then empty); true does not prove p non-empty.
bool simplify(const Domain& d, Polytope& p);

// A line a x + b y = c of the plane of two components.
struct PlaneLine {
  double a, b, c;
};
// p's convex polygon in the plane of components x < y (p's facets use no other component):
// each vertex as the two lines meeting there, counter-clockwise, a degenerate polygon's
// vertices repeated; empty when p is. For exact constructions elsewhere (the lines' doubles are
// p's own).
std::vector<std::pair<PlaneLine, PlaneLine>> polygon_vertices(const Polytope& p, std::size_t x,
                                                              std::size_t y);

// Exact emptiness (an exact linear program when facets remain after the exact tests against
// the box).
bool empty(const Domain& d, const Polytope& p);
// The tight interval hull: each bound the exact optimum of a linear program, rounded outward to
// the nearest double when it is not one. On a component no facet uses, the box's interval.
Box hull(const Domain& d, const Polytope& p);
// Exact membership of a point of the domain (on a circle its value at the seam is read both as
// min and as max).
bool contains(const Domain& d, const Polytope& p, const Point& x);
// Whether two polytopes share a point (across a circular component's seam too).
bool touch(const Domain& d, const Polytope& p, const Polytope& q);

// p ∩ q, appended to `out` as non-empty parts (two or more only where an arc of one meets an
// arc of the other twice).
void intersect(const Domain& d, const Polytope& p, const Polytope& q, PolytopeList& out);
// cl(p \ q), peeled: first along q's box, component by component as the core's box subtraction
// peels (docs/design.md §3.2), then inside q's box facet by facet, the part outside facet i and
// inside facets 1..i-1. Parts whose open version is empty (they would only touch q) are left
// out, so the closure is exact. Appends non-empty, interior-disjoint parts to `out`.
void subtract(const Domain& d, const Polytope& p, const Polytope& q, PolytopeList& out);

// The n-dimensional volume (0 for a polytope of lower dimension), in double precision.
double volume(const Domain& d, const Polytope& p);

}  // namespace intervote::linear
