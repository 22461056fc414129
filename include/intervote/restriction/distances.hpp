#pragma once

#include "intervote/geometry/box.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote {

// A restriction kind's exact distances, in normalized distance (each component divided by its
// width, geodesic on circles): an optional capability (Restriction::distances) for the kinds
// with geometry. The chebyshev selector reads clearances, the empty-agenda fallback violations.
class Distances {
 public:
  virtual ~Distances() = default;
  // How far x is from the forbidden set (the complement of F); 0 when x is not admitted.
  virtual double clearance(const Domain& d, const Point& x) const = 0;
  // How far x is from the nearest admitted point; 0 when x is admitted, infinity when none is.
  virtual double violation(const Domain& d, const Point& x) const = 0;
};

// r's clearance at x: exact when r declares Distances, else probed — the 2n axis directions from
// x searched with admits() (to 2^-20 of a width), an upper estimate of the Euclidean distance.
double clearance(const Restriction& r, const Domain& d, const Point& x);
// r's violation at x, the same way (the probe gives infinity when no admitted point is found).
double violation(const Restriction& r, const Domain& d, const Point& x);
// The probes alone, for a kind whose Distances are exact for one of the two only.
double probed_clearance(const Restriction& r, const Domain& d, const Point& x);
double probed_violation(const Restriction& r, const Domain& d, const Point& x);

}  // namespace intervote
