#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>

#include "intervote/geometry/box.hpp"

namespace intervote {

class Restriction;
class Rng;

// How a paving classifies a region it cannot represent exactly (IBEX's Set with YES / NO / MAYBE
// leaves). Every bound is on work: a paving never runs unbounded.
struct PavingOptions {
  // Boundary cells are bisected (widest side first, widths relative to their component) until
  // every side is at most `tolerance` of its component's width.
  double tolerance = 1.0 / 64;
  // Most cells one paving holds; past it boundary cells stay as they are (counted in size()).
  std::size_t max_cells = 2048;
  // Points tried per piece without a proved-inside cell (cell centres, then seeded random points)
  // before the piece is declared undecided.
  int witness_budget = 64;
  // An undecided piece (no point found, not proved empty) is kept (the default: a restriction
  // never removes what it could not prove infeasible) or dropped.
  bool keep_undecided = true;
  // A search for a point of a boundary cell admitted by every restriction (a solver's, such as
  // intervote::nlopt's find_witness), tried after the cell centres and random points; every point
  // it returns is checked again against the exact set.
  std::function<std::optional<Point>(const Domain&, const Box&,
                                     std::span<const std::shared_ptr<const Restriction>>, Rng&)>
      witness;
};

}  // namespace intervote
