#pragma once

#include <optional>
#include <span>

#include "intervote/geometry/box.hpp"
#include "intervote/nlopt/witness.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::nlopt {

struct HullOptions {
  // The first witness (see find_witness).
  WitnessOptions witness;
  // NLopt evaluations to push each face of the inner hull outward (COBYLA, constrained).
  int evaluations_per_face = 150;
  // classify() calls to move each face of the outer hull inward.
  int classifications_per_face = 200;
  // Cells no narrower than this (relative to their component's width in the input hull) are
  // still bisected by the outer search.
  double tolerance = 1e-6;
};

struct TightHull {
  // A certified outer hull: every point of the input hull admitted by all restrictions lies in
  // it (up to the rounding of admits() at the boundary, see PredicateRestriction). Each face
  // moved inward only across cells some restriction proved outside, and never past a witness.
  Box outer;
  // The hull of the admitted points found (an inner estimate of the true hull: NLopt's extremes,
  // each re-checked with admits()); nullopt when no point was found.
  std::optional<Box> inner;
  // Every cell of the input hull was proved outside some restriction: the set is empty.
  bool proved_empty = false;
};

// Shrinks `hull` (an outer hull of S = hull ∩ every restriction) toward S's hull: NLopt
// minimises and maximises each coordinate over S from a witness (the inner hull), and a
// best-first bisection with classify() proves how far each face of the outer hull may move.
// The true hull lies between `inner` and `outer`. Circular components whose hull is the whole
// circle keep it (an arc's ends are not faces). Deterministic for the same generator state.
TightHull tighten_hull(const Domain& d, const Box& hull,
                       std::span<const RestrictionPtr> restrictions, Rng& rng,
                       const HullOptions& options = {});

}  // namespace intervote::nlopt
