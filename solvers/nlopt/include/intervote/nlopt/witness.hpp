#pragma once

#include <optional>
#include <span>

#include "intervote/geometry/box.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::nlopt {

// NLopt's derivative-free local optimisers the searches may use.
enum class LocalAlgorithm { subplex, cobyla, bobyqa, nelder_mead };

struct WitnessOptions {
  // Evaluations of the restrictions, over all starts (the first point of each start included).
  int max_evaluations = 1200;
  // Starting points: the centre of the box, then points drawn uniformly from the caller's
  // generator (dimension draws per start; (starts - 1) * dimension at most).
  int starts = 6;
  LocalAlgorithm algorithm = LocalAlgorithm::subplex;
};

// What a search did (for decisions that count undecided pieces, and for tests).
struct WitnessReport {
  int evaluations = 0;   // objective evaluations
  int starts = 0;        // local searches begun
  int nlopt_errors = 0;  // NLopt exceptions caught (roundoff_limited, invalid_argument, ...)
};

// A point of box b admitted by every restriction, or nullopt when none was found within the
// budget (which proves nothing: an empty result is "undecided", not "empty").
//
// How: NLopt minimises the worst violation max_k v_k(x) over b (coordinates scaled to [0, 1]),
// with a stop value just below 0, from the box centre and then from seeded random points. v_k
// is g(x) for a PredicateRestriction (its g <= 0 form, NaN counted as a large violation), the
// signed normalised distance to a BoxRestriction's box, and 0 / 1 (admitted or not) for any
// other kind. The first evaluated point that every restriction admits() is the witness: every
// point is re-checked with admits(), whatever NLopt reports (a flat objective makes NLopt
// report success on infeasible points). NLopt's exceptions (roundoff_limited, forced_stop,
// runtime_error, invalid_argument, bad_alloc) are caught and never escape.
//
// Deterministic: the same inputs and generator state give the same witness, bit for bit.
// Circular components are searched along the arc of b (an arc through the seam included).
std::optional<Point> find_witness(const Domain& d, const Box& b,
                                  std::span<const RestrictionPtr> restrictions, Rng& rng,
                                  const WitnessOptions& options = {},
                                  WitnessReport* report = nullptr);

}  // namespace intervote::nlopt
