#pragma once

// What the NLopt searches share: a box as the unit cube (one coordinate per component of
// positive width, along the arc on a circle), the signed violation of a restriction, and the
// certified verdict of a list of restrictions.

#include <cstddef>
#include <span>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/nlopt/witness.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::nlopt::detail {

class SearchSpace {
 public:
  SearchSpace(const Domain& d, const Box& b);

  const Domain& domain() const { return d_; }
  const Box& box() const { return b_; }
  // Coordinates of the cube (components of b with positive width).
  std::size_t dimension() const { return free_.size(); }
  const std::vector<std::size_t>& free_components() const { return free_; }

  // The point of b at cube coordinates u (circular components wrapped onto the circle).
  void point(std::span<const double> u, Point& x) const;
  // Offset of x_i along b_i from its lower end (along the arc on a circle), in [0, width].
  double offset(std::size_t i, double xi) const;

 private:
  const Domain& d_;
  Box b_;
  std::vector<std::size_t> free_;
  std::vector<double> width_;
};

// The worst violation v(x) = max_k v_k(x) (see find_witness), and whether x is admitted by every
// restriction (checked with admits() whenever the violations allow it).
struct Violation {
  double worst = 0.0;
  bool admitted = false;
};
Violation violation(const Domain& d, std::span<const RestrictionPtr> rs, const Point& x);
// v_k(x) of one restriction.
double violation(const Domain& d, const Restriction& r, const Point& x);

// outside when one restriction proves b outside, inside when all prove it inside.
Verdict judge(std::span<const RestrictionPtr> rs, const Box& b);

// The two halves of b split at the middle of component i (along the arc on a circle); they
// share the split value, so together they cover b exactly.
std::pair<Box, Box> split(const Domain& d, const Box& b, std::size_t i);

// NLopt algorithm for a dimension (BOBYQA and Nelder-Mead need at least 2 coordinates).
int nlopt_algorithm(LocalAlgorithm a, std::size_t dimension);

}  // namespace intervote::nlopt::detail
