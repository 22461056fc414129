#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "intervote/region/region.hpp"

namespace intervote::linear {
struct Polytope;
}

namespace intervote::cgal {

// The exact types are declared only: their definitions hold CGAL's types, and a translation
// unit that wants them includes intervote/cgal/exact.hpp. This header compiles without CGAL.
class Plane;
class PlaneSet;

// A closed set that polygon restrictions make of alternatives: a union of cells, each an exact
// polygon set over two components (the plane) times a box over the other components, plus the
// lower-dimensional parts a closed intersection can leave (a discrete proposal, a kept set that
// only touches the alternative): segments and points of the plane times a box.
//
// Invariants: cells are pairwise interior-disjoint and non-empty; every set lies in the band of
// the plane (a circular component cut at its seam); a cell's and a part's `rest` is a box over
// the whole domain whose two plane components span their whole range. Regions are immutable and
// may be shared across threads for reading (CGAL's lazy exact numbers are thread-safe when
// CGAL_HAS_THREADS is defined, which the build checks).
class PolygonRegion final : public Region {
 public:
  // Polygon sets are shared between regions that did not change them.
  struct Cell {
    std::shared_ptr<const PlaneSet> shape;
    Box rest;
  };
  // A closed segment of the plane (a point) times a box; defined in exact.hpp (CGAL points).
  struct Thin;

  PolygonRegion(std::shared_ptr<const Domain> domain, const Plane& plane, std::vector<Cell> cells);
  PolygonRegion(std::shared_ptr<const Domain> domain, const Plane& plane, std::vector<Cell> cells,
                std::vector<Thin> thin);
  ~PolygonRegion() override;
  // The exact union of boxes (each box a rectangle, cut at the seams), on the given plane.
  static std::shared_ptr<PolygonRegion> from_boxes(std::shared_ptr<const Domain> domain,
                                                   const Plane& plane, std::span<const Box> boxes);
  // The same on the plane of components first < second, without naming an exact type (throws
  // Error unless first < second < domain size).
  static std::shared_ptr<PolygonRegion> from_boxes(std::shared_ptr<const Domain> domain,
                                                   std::size_t first, std::size_t second,
                                                   std::span<const Box> boxes);

  // The exact union of convex polytopes (intervote::linear's parts) whose facets use only the
  // plane's components; nullptr when one uses another.
  static std::shared_ptr<PolygonRegion> from_polytopes(std::shared_ptr<const Domain> domain,
                                                       const Plane& plane,
                                                       std::span<const linear::Polytope> parts);

  // The exact parts (their types complete in exact.hpp).
  const Plane& plane() const { return *plane_; }
  const std::vector<Cell>& polygon_cells() const { return cells_; }
  const std::vector<Thin>& thin_parts() const { return thin_; }

  // cl(region ∩ F) for a closed set F of the plane (times the whole range of the other
  // components), and cl(region \ R) for a closed R: what a polygon restriction computes.
  RegionPtr keep_set(const PlaneSet& f) const;
  RegionPtr forbid_set(const PlaneSet& r) const;

  std::string_view kind() const override { return "polygon"; }
  bool empty() const override;
  Box hull() const override;
  bool contains(const Point& x) const override;
  double measure() const override;
  bool is_box() const override { return false; }
  // Polygons with holes over all cells, plus the lower-dimensional parts.
  std::size_t size() const override;
  RegionList pieces() const override;
  RegionList cells() const override;
  Verdict classify(const Box& b) const override;
  RegionPtr keep(const Box& k) const override;
  RegionPtr forbid(const Box& r) const override;
  std::optional<Point> sample(Rng& rng) const override;
  std::optional<Point> nearest(const Point& x) const override;
  RegionShape shape() const override;

 private:
  RegionPtr make(std::vector<Cell> cells, std::vector<Thin> thin) const;

  std::shared_ptr<const Plane> plane_;
  std::vector<Cell> cells_;
  std::vector<Thin> thin_;
  // The exact hull is computed once, when first asked (pieces are sorted by it, then summarised).
  mutable std::once_flag hull_once_;
  mutable Box hull_;
};

}  // namespace intervote::cgal
