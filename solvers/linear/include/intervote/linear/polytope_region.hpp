#pragma once

#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "intervote/linear/polytope.hpp"
#include "intervote/region/region.hpp"

namespace intervote::linear {

// A closed set that linear restrictions make of alternatives: a union of convex polytopes
// (polytope.hpp), pairwise interior-disjoint and non-empty. Exact: membership, emptiness and
// hulls are decided without rounding; the only rounded values are a hull's bounds that are not
// doubles (rounded outward) and the volume. Regions are immutable and may be shared across
// threads for reading.
class PolytopeRegion final : public Region {
 public:
  PolytopeRegion(std::shared_ptr<const Domain> domain, std::vector<Polytope> parts);
  // With the parts' hulls already known (hull(domain, parts[i]) each).
  PolytopeRegion(std::shared_ptr<const Domain> domain, std::vector<Polytope> parts,
                 std::vector<Box> part_hulls);
  // The region of these parts: a BoxRegion when none has a facet (so the box path takes over).
  static RegionPtr make(std::shared_ptr<const Domain> domain, std::vector<Polytope> parts,
                        std::vector<Box> part_hulls = {});
  // A union of boxes as polytopes.
  static std::vector<Polytope> parts_of(std::span<const Box> boxes);

  const std::vector<Polytope>& parts() const { return parts_; }
  // The tight hull of each part, computed once.
  const std::vector<Box>& part_hulls() const;

  // cl(region ∩ F) for a convex F, and cl(region \ R) for a convex R: what a linear
  // restriction computes. `parts` are the region's parts (a BoxRegion's boxes as polytopes).
  static RegionPtr keep_set(const std::shared_ptr<const Domain>& domain,
                            std::span<const Polytope> parts, const Polytope& f);
  static RegionPtr forbid_set(const std::shared_ptr<const Domain>& domain,
                              std::span<const Polytope> parts, const Polytope& r);

  // cl(region ∩ (F_1 ∪ F_2 ∪ ...)) and cl(region \ (R_1 ∪ R_2 ∪ ...)) for convex sets that
  // cover a non-convex one (a polygon's convex parts, its copies a period apart; they may
  // overlap): the union of the intersections, each without the sets before it, and the
  // differences in turn.
  static RegionPtr keep_any(const std::shared_ptr<const Domain>& domain,
                            std::span<const Polytope> parts, std::span<const Polytope> sets);
  static RegionPtr forbid_all(const std::shared_ptr<const Domain>& domain,
                              std::span<const Polytope> parts, std::span<const Polytope> sets);

  std::string_view kind() const override { return "polytope"; }
  bool empty() const override { return parts_.empty(); }
  Box hull() const override;
  bool contains(const Point& x) const override;
  double measure() const override;
  bool is_box() const override { return parts_.size() == 1 && parts_[0].is_box(); }
  std::size_t size() const override { return parts_.size(); }
  RegionList pieces() const override;
  RegionList cells() const override;
  Verdict classify(const Box& b) const override;
  RegionPtr keep(const Box& k) const override;
  RegionPtr forbid(const Box& r) const override;
  // One part: its Chebyshev centre in normalized coordinates (an exact linear program, the
  // facets' norms as doubles), rounded to a held point; several: nullopt.
  std::optional<Point> centre() const override;
  // Uniform on the parts of highest dimension, drawn by rejection inside each part's hull (a
  // part too thin for that gives its point nearest to its hull's midpoint).
  std::optional<Point> sample(Rng& rng) const override;
  // The projection (onto the exact polygon over one or two coupled components, by alternating
  // projections over more), rounded to a double point the region holds.
  std::optional<Point> nearest(const Point& x) const override;
  RegionShape shape() const override;

 private:
  std::vector<Polytope> parts_;
  void compute_hulls() const;

  mutable std::once_flag hull_once_;
  mutable std::vector<Box> part_hulls_;
  mutable Box hull_;
};

}  // namespace intervote::linear
