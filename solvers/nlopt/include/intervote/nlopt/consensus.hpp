#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "intervote/pipeline/alternative.hpp"
#include "intervote/select/point_selector.hpp"

namespace intervote::nlopt {

struct ConsensusOptions {
  // Cells of the winning region searched when the unconstrained optimum lies outside it (the
  // cells whose nearest point to that optimum scores best).
  std::size_t cells = 8;
  // NLopt evaluations of each local search (subplex, bounded by the cell).
  int evaluations = 200;
};

// The sum over behaviours of the normalised distance from x to the behaviour's nearest proposal
// (0 inside it; components a proposal is indifferent to span the domain and add nothing).
// Behaviours without a proposal add nothing.
double disagreement(const Domain& d, std::span<const std::vector<Alternative>> proposals,
                    const Point& x);

// "consensus": the point of the winning region that minimises disagreement(), the action every
// behaviour is least unhappy with together (a geometric median of the proposals, held inside
// the exact region). How: NLopt's subplex minimises it over the region's hull from the hull's
// centre; a minimiser the region contains is the answer (disagreement is convex on linear
// components, so a minimum over the hull inside the region is the region's minimum). Otherwise
// the best `cells` cells, ranked by disagreement at their nearest point to that minimiser, are
// searched within their bounds; every point is checked with contains() and moved onto the region
// with nearest() when it is not. Falls back to the region's median. Deterministic (no random
// draws), NLopt's exceptions caught.
class ConsensusSelector final : public PointSelector {
 public:
  explicit ConsensusSelector(const ConsensusOptions& options = {}) : options_(options) {}
  std::string_view name() const override { return "consensus"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;

 private:
  ConsensusOptions options_;
};

}  // namespace intervote::nlopt
