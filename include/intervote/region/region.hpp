#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/box.hpp"
#include "intervote/geometry/domain.hpp"
#include "intervote/region/region_shape.hpp"

namespace intervote {

class Rng;
class Region;
class Restriction;
enum class Verdict;
// Regions are immutable once built, so they are shared freely (never across a mutation).
using RegionPtr = std::shared_ptr<const Region>;
// Pieces or cells of a region: most regions have one or two, held without a heap allocation.
using RegionList = boost::container::small_vector<RegionPtr, 2>;

// The exact set an alternative becomes once restrictions are applied: a closed subset of the
// domain. Kinds: "box" (BoxRegion, a union of boxes) and "paved" (PavedRegion, a paving under
// restrictions no exact algebra covers) in the core, "polygon" (intervote::cgal's PolygonRegion)
// in a solver. The pipeline only talks to this interface.
class Region : public std::enable_shared_from_this<Region> {
 public:
  explicit Region(std::shared_ptr<const Domain> domain) : domain_(std::move(domain)) {}
  virtual ~Region() = default;

  const Domain& domain() const { return *domain_; }
  const std::shared_ptr<const Domain>& domain_ptr() const { return domain_; }

 protected:
  // This region as a shared pointer when it is owned by one (a restriction that changes nothing
  // returns its input), else nullptr.
  RegionPtr shared_self() const { return weak_from_this().lock(); }

 public:
  // "box", "paved", "polygon": what represents the set (printed in decisions).
  virtual std::string_view kind() const = 0;
  virtual bool empty() const = 0;
  // Tight interval hull (on a circle the shortest arc covering the set); for a paving an outer
  // hull (it holds every point of the set), what the vote ranks.
  virtual Box hull() const = 0;
  // The hull of what is proved to be in the set (a paving's proved cells and witness points):
  // the true hull lies between it and hull(). hull() itself for exact kinds; nullopt when
  // nothing is proved.
  virtual std::optional<Box> inner_hull() const {
    if (empty()) return std::nullopt;
    return hull();
  }
  virtual bool contains(const Point& x) const = 0;
  // n-dimensional volume (0 for a set of lower dimension).
  virtual double measure() const = 0;
  // Whether the set is exactly its hull (one box): then it is a product of intervals, and a
  // selector may draw each component on its own.
  virtual bool is_box() const = 0;
  // Size of the representation (boxes, polygons, cells): what the agenda cap counts.
  virtual std::size_t size() const = 0;

  // The connected pieces, in canonical order (docs/design.md §3.3).
  virtual RegionList pieces() const = 0;
  // The finest natural parts (the boxes of a union of boxes), in canonical order.
  virtual RegionList cells() const = 0;

  // Where box b lies relative to the region (a certified answer or boundary).
  virtual Verdict classify(const Box& b) const = 0;

  // Region ∩ k and cl(region \ r) for a box: every kind supports the box algebra.
  virtual RegionPtr keep(const Box& k) const = 0;
  virtual RegionPtr forbid(const Box& r) const = 0;
  // cl(region ∩ F) for a restriction this kind has no exact algebra for: by default a paving
  // (PavedRegion) of this region under the restriction, certified by the restriction's classify.
  virtual RegionPtr constrain(const std::shared_ptr<const Restriction>& r) const;
  // The region as its union of boxes, when it is one (BoxRegion; canonical order): a capability
  // that lets the box algebra and the box summaries work on the boxes themselves.
  virtual const BoxList* as_boxes() const { return nullptr; }
  // Pieces of this region that are neither proved non-empty nor proved empty (a paving's
  // undecided pieces); 0 for exact kinds.
  virtual std::size_t undecided() const { return 0; }

  // The centre of the largest ball (in normalized distance) inside the set, when the kind can
  // find it (a convex polytope: an exact linear program), rounded to a point contains() holds;
  // nullopt otherwise. A capability the chebyshev selector uses.
  virtual std::optional<Point> centre() const { return std::nullopt; }
  // A point drawn uniformly from the set, or nullopt if the kind cannot draw one. A point
  // returned is one contains() holds.
  virtual std::optional<Point> sample(Rng& rng) const = 0;
  // The point of the set nearest to x in normalized distance, or nullopt when empty. A point
  // returned is one contains() holds, so a set that holds no double point (an exact polygon
  // sliver thinner than rounding) gives nullopt from both, though it is not empty().
  virtual std::optional<Point> nearest(const Point& x) const = 0;

  // The set in plain numbers (region_shape.hpp), for tools that export or draw it. Each kind
  // gives its own exact representation; by default, the hulls of the cells (not exact).
  virtual RegionShape shape() const;

 private:
  std::shared_ptr<const Domain> domain_;
};

}  // namespace intervote
