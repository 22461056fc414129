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

class Restriction;
using RestrictionPtr = std::shared_ptr<const Restriction>;

// A behaviour's restriction: a feasible set F (or a forbidden set R, F its complement).
// Applying it to a region gives cl(region ∩ F). New kinds (polygons, nonlinear predicates)
// implement this interface; the pipeline never asks which kind it holds.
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
  // How far x is from the forbidden set (the complement of F), in normalized distance (each
  // component divided by its width, geodesic on circles); 0 when x is not admitted. The default
  // probes the 2n axis directions from x with admits() (to 2^-20 of a width), an upper estimate
  // of the Euclidean distance; kinds with geometry override it exactly.
  virtual double clearance(const Domain& d, const Point& x) const;
  // The converse, for the empty-agenda fallback (fallback.hpp): how far x is from the nearest
  // admitted point, in normalized distance; 0 when x is admitted, infinity when no admitted point
  // is found. The default probes the axis directions from x as clearance() does (an upper
  // estimate); kinds with geometry override it exactly.
  virtual double violation(const Domain& d, const Point& x) const;
  // How finely a region under this restriction is paved when no exact algebra applies (a
  // paving under several restrictions takes the finest tolerance and the largest budgets).
  virtual PavingOptions paving() const { return {}; }
};

}  // namespace intervote
