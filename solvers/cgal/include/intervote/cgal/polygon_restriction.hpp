#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "intervote/restriction/distances.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::linear {
struct Polytope;
}

namespace intervote::cgal {

// Declared only, as in polygon_region.hpp: intervote/cgal/exact.hpp completes them (CGAL).
class Plane;
class PlaneSet;

// Keep a polygon (F = the polygon) or forbid one (R = the polygon) over two named components;
// the other components are unrestricted. The polygon is simple, optionally with holes (its set
// is the outer polygon minus the holes' interiors). Coordinates on a circular component may
// reach past [min, max] (a heading from -10 to 10): the polygon is mapped onto the circle by
// cutting it at the seam (its copies shifted by whole periods, intersected with the band).
//
// A polygon without holes whose edges lie on lines with exact double coefficients (integer or
// binary-fraction coordinates, say) is applied as convex parts (itself when convex, else its
// slabs across one axis) by the linear solver's peeling (intervote::linear: exact, and a
// rectangle is a box restriction); a polygon with holes, a union of shapes, one with other
// coordinates, or a region flat on a circle's seam goes to a CGAL polygon set.
// apply() is exact on BoxRegion, PolytopeRegion (over the plane) and PolygonRegion over the same
// two components; any other region is handed to its constrain() (the core's paving, certified by
// classify()).
class PolygonRestriction final : public Restriction, public Distances {
 public:
  using Mode = RestrictionMode;
  using Vertex = std::array<double, 2>;  // {x, y}: values of over[0] and over[1]
  using Ring = std::vector<Vertex>;

  // Throws InputError naming the field: `field.over[k]` (unknown component), `field.over` (one
  // component twice), `field.points[k]` / `field.holes[h][k]` (a non-finite, subnormal or
  // repeated vertex, or one more than 2^40 widths of its component outside the component's
  // range), `field.points` / `field.holes[h]` (fewer than 3 vertices, zero area,
  // self-intersecting, or spanning more than 4 periods of a circular component).
  PolygonRestriction(std::shared_ptr<const Domain> domain, const std::array<std::string, 2>& over,
                     const Ring& outer, const std::vector<Ring>& holes, Mode mode,
                     const std::string& field = "polygon");

  // Several polygons with holes, their union kept or forbidden: e.g. a nonlinear predicate
  // polygonised within a stated tolerance (intervote::nlopt::polygonise gives this shape).
  // Errors name `field[k].points` / `field[k].holes[h]`; no shape at all is an error on `field`.
  struct Shape {
    Ring outer;
    std::vector<Ring> holes;
  };
  PolygonRestriction(std::shared_ptr<const Domain> domain, const std::array<std::string, 2>& over,
                     const std::vector<Shape>& shapes, Mode mode,
                     const std::string& field = "polygon");

  Mode mode() const { return mode_; }
  // The exact parts (their types complete in exact.hpp).
  const Plane& plane() const { return *plane_; }
  // The polygon on the band of the plane (cut at the seams): F for keep, R for forbid.
  const PlaneSet& set() const { return band(); }
  // The polygon as convex polytopes on the band, when it goes the linear route (else nullptr;
  // intervote/linear/polytope.hpp completes the type).
  const std::vector<linear::Polytope>* convex_parts() const { return convex_.get(); }

  std::string_view kind() const override { return "polygon"; }
  RegionPtr apply(const RegionPtr& region) const override;
  bool admits(const Point& x) const override;
  Verdict classify(const Box& b) const override;
  const Distances* distances() const override { return this; }
  // Exact up to rounding: the normalized distance from x to the polygon's boundary (keep) or to
  // the polygon (forbid), geodesic on circles; 0 when x is not admitted.
  double clearance(const Domain& d, const Point& x) const override;
  // Probed along the axes (distances.hpp).
  double violation(const Domain& d, const Point& x) const override;

 private:
  // Held by pointer so that this header needs no CGAL (nor Eigen) definition.
  std::shared_ptr<const Domain> domain_;
  std::shared_ptr<const Plane> plane_;
  Mode mode_;
  std::shared_ptr<const std::vector<linear::Polytope>> convex_;  // null: not the linear route
  // The polygon set as given (checked; Raw wraps its CGAL type, in the source), the band set and
  // its copies one period away (a point on a seam sees both sides of it). The band sets are
  // built on first use: most of a restriction's cost, never needed by a polygon that goes the
  // linear route on box regions.
  struct Raw;
  std::shared_ptr<const Raw> raw_;
  std::string field_;
  mutable std::once_flag built_;
  mutable std::shared_ptr<const PlaneSet> band_, extended_;

  void init(std::shared_ptr<const Raw> raw, const std::string& field);
  const PlaneSet& band() const;
  const PlaneSet& extended_set() const;
};

}  // namespace intervote::cgal
