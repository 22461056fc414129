#pragma once

#include <memory>
#include <string_view>

#include "intervote/geometry/box.hpp"
#include "intervote/region/paving_options.hpp"
#include "intervote/region/region.hpp"

namespace intervote {

// Where a box lies relative to a closed set S (IBEX's YES / NO / MAYBE): inside, every point of
// the box is in S; outside, no point of the box's interior is; boundary, neither is proved.
// A classification may answer boundary when it cannot decide, never inside or outside wrongly.
enum class Verdict { inside, outside, boundary };

// Whether a restriction's set is the feasible set F (keep) or the forbidden set R (forbid, F
// its complement).
enum class RestrictionMode { keep, forbid };

// A restriction that is one box kept or forbidden: what the box algebra (box.hpp) applies
// exactly, without building a region.
struct BoxForm {
  Box box;
  RestrictionMode mode = RestrictionMode::forbid;
};

class Distances;
class Inequality;
class Separator;
class Restriction;
using RestrictionPtr = std::shared_ptr<const Restriction>;

// A behaviour's restriction: a feasible set F (or a forbidden set R, F its complement).
// Applying it to a region gives cl(region ∩ F). New kinds (polygons, nonlinear predicates)
// implement this interface; the pipeline never asks which kind it holds, only which optional
// capabilities it declares (as_box, distances, as_inequality, separator).
class Restriction : public std::enable_shared_from_this<Restriction> {
 public:
  virtual ~Restriction() = default;

  // "box", "polygon", "nonlinear".
  virtual std::string_view kind() const = 0;
  // cl(region ∩ F): a new region, possibly empty or in several pieces.
  virtual RegionPtr apply(const RegionPtr& region) const = 0;
  // x ∈ cl(F). For a forbidden set: x is not in the interior of R.
  virtual bool admits(const Point& x) const = 0;
  // Where box b lies relative to cl(F) (a certified answer or boundary).
  virtual Verdict classify(const Box& b) const = 0;
  // How finely a region under this restriction is paved when no exact algebra applies (a
  // paving under several restrictions takes the finest tolerance and the largest budgets).
  virtual PavingOptions paving() const { return {}; }

  // Capabilities, declared by the kinds that have them (nullptr otherwise).
  // The restriction as one box kept or forbidden, when it is one: the restriction phase then
  // cuts a union of boxes in place (the paper's Table 1) instead of building regions.
  virtual const BoxForm* as_box() const { return nullptr; }
  // Exact distances to F and to its complement (distances.hpp); without them, clearance() and
  // violation() probe admits() along the axes.
  virtual const Distances* distances() const { return nullptr; }
  // The restriction as {x : g(x) <= 0} with g computable at points (inequality.hpp), for
  // searches that minimise g to find an admitted point.
  virtual const Inequality* as_inequality() const { return nullptr; }
  // Contractors for the set and for what it does not admit (separator.hpp): a paving under this
  // restriction cuts off what they prove and bisects only the rest. Without one, a paving
  // classifies whole cells.
  virtual const Separator* separator() const { return nullptr; }
};

}  // namespace intervote
