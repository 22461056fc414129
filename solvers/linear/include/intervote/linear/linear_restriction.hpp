#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "intervote/linear/polytope.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::linear {

// One half-space sum(a_i x_i) <= le over named components (a component not named has
// coefficient 0). On a circular component x_i is the value's representative in [min, max), so
// a half-space never wraps: the set lies in the band of the circle cut at its seam, and its
// closure meets the seam's point from both sides as the band's ends do.
struct HalfSpace {
  std::vector<std::pair<std::string, double>> a;
  double le = 0.0;
};

// Keep (F) or forbid (R) a conjunction of half-spaces: a convex polytope over any components.
// A conjunction that is a box (each half-space bounds one component, at a bound that is a
// double) is that box restriction: it declares as_box() and decides exactly as the box path.
// Otherwise apply() is exact on BoxRegion and PolytopeRegion (polytope_region.hpp); other
// regions are handed to their constrain() (a paving, certified by classify()).
class LinearRestriction final : public Restriction {
 public:
  using Mode = RestrictionMode;

  // Throws InputError naming the field: `field[k].a.NAME` (an unknown component, or a
  // coefficient that is not finite or, non-zero, of magnitude outside [2^-100, 2^100]),
  // `field[k].a` (no non-zero coefficient), `field[k].le` (a bound that is not finite or of
  // magnitude past 2^200), `field` (no half-space).
  LinearRestriction(std::shared_ptr<const Domain> domain, const std::vector<HalfSpace>& halves,
                    Mode mode, const std::string& field = "linear");

  Mode mode() const { return mode_; }
  // The set (F for keep, R for forbid) within the domain; nullptr when it is empty.
  const Polytope* set() const { return empty_ ? nullptr : &set_; }

  std::string_view kind() const override { return "linear"; }
  RegionPtr apply(const RegionPtr& region) const override;
  bool admits(const Point& x) const override;
  Verdict classify(const Box& b) const override;
  const BoxForm* as_box() const override { return box_ ? box_->as_box() : nullptr; }
  const Distances* distances() const override { return box_ ? box_->distances() : nullptr; }
  const Separator* separator() const override { return box_ ? box_->separator() : nullptr; }

 private:
  std::shared_ptr<const Domain> domain_;
  Mode mode_;
  Polytope set_;
  bool empty_ = false;
  // The box restriction this one is, when it is one.
  std::shared_ptr<const BoxRestriction> box_;
};

}  // namespace intervote::linear
