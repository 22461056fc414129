#pragma once

#include <memory>
#include <string_view>

#include "intervote/box.hpp"
#include "intervote/region.hpp"

namespace intervote {

// A behaviour's restriction: a feasible set F (or a forbidden set R, F its complement).
// Applying it to a region gives cl(region ∩ F). New kinds (polygons, nonlinear predicates)
// implement this interface; the pipeline never asks which kind it holds.
class Restriction {
 public:
  virtual ~Restriction() = default;

  // "box", "polygon", "nonlinear".
  virtual std::string_view kind() const = 0;
  // cl(region ∩ F): a new region, possibly empty or in several pieces.
  virtual RegionPtr apply(const RegionPtr& region) const = 0;
  // x ∈ cl(F). For a forbidden set: x is not in the interior of R.
  virtual bool admits(const Point& x) const = 0;
};

using RestrictionPtr = std::shared_ptr<const Restriction>;

}  // namespace intervote
