#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "intervote/pipeline/behavior.hpp"
#include "intervote/pipeline/options.hpp"

namespace intervote {

// One alternative entering the restriction phase, with its provenance.
struct Candidate {
  std::size_t behavior = 0;
  std::size_t proposal = 0;  // index into that behaviour's proposals
  Box box;
};

// Phase 1 of Algorithm 1 under a method's choices (docs/design.md §5).
struct Proposals {
  // preferred[b]: behaviour b's proposals as it will measure the agenda against them.
  std::vector<std::vector<Alternative>> preferred;
  // The alternatives put on the agenda (a Joker proposal becomes several).
  std::vector<Candidate> candidates;
};

// discrete: each proposed interval becomes its midpoint. Indifference: domain (kept as the
// whole component), current (becomes the current value, which the behaviour then prefers;
// throws InputError on "current" without one), joker (completed by the Cartesian product with
// the distinct values the other behaviours' alternatives give that component, in ascending
// order — the current value, or else the component's midpoint, when no other gives one).
// More than `cap` candidates throw LimitError (the agenda cap) before they are built: a Joker
// product grows with the product of the values.
Proposals propose(const Domain& d, const std::vector<Behavior>& behaviors, AlternativeForm form,
                  Indifference indifference, const std::optional<Point>& current,
                  std::size_t cap = static_cast<std::size_t>(-1));

// Buffers that propose_into keeps between calls (a Workspace holds them, workspace.hpp):
// once grown to the largest decision, proposing allocates nothing.
struct ProposalBuffers {
  std::vector<std::vector<Alternative>> spare;  // lists of behaviours beyond the current count
  std::vector<std::vector<Interval>> values;    // joker: the values of each component
};
// The same as propose, into `out`, reusing its storage and `buffers`.
void propose_into(const Domain& d, const std::vector<Behavior>& behaviors, AlternativeForm form,
                  Indifference indifference, const std::optional<Point>& current, std::size_t cap,
                  Proposals& out, ProposalBuffers& buffers);

}  // namespace intervote
