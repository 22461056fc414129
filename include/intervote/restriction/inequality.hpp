#pragma once

#include <span>

namespace intervote {

// A restriction kind's point function g, for the kinds given as F = {x : g(x) <= 0} (the
// predicates of intervote::nlopt): an optional capability (Restriction::as_inequality) that
// lets a search for an admitted point minimise g instead of asking admits() alone.
class Inequality {
 public:
  virtual ~Inequality() = default;
  // g at x (one value per domain component): x is admitted exactly when g(x) <= 0; NaN where g
  // is undefined.
  virtual double g(std::span<const double> x) const = 0;
};

}  // namespace intervote
