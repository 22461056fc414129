#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/box.hpp"
#include "intervote/pipeline/decision.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/region/connected.hpp"
#include "intervote/region/region.hpp"

namespace intervote {

// One candidate after the restriction phase: the union of `boxes` (canonical order) while
// every restriction applied to it had a box form (Restriction::as_box), else `region`.
struct RestrictedCandidate {
  BoxList boxes;
  RegionPtr region;

  bool empty() const { return region ? region->empty() : boxes.empty(); }
  // Boxes or cells held: what the agenda cap counts.
  std::size_t cells() const { return region ? region->size() : boxes.size(); }
};

// What the restriction phase leaves of the candidates. Reused from decision to decision: the
// lists keep their capacity (they are never shrunk below `size`, which counts them).
struct Restricted {
  std::size_t size = 0;                         // candidates
  std::vector<RestrictedCandidate> candidates;  // [j] of Proposals::candidates[j]
  BoxList spare;                                // where one restriction's result is built
};

// One part of a candidate that may become an agenda entry: a region, or a run of boxes of a
// candidate still made of boxes (no region is built for it until it enters the agenda).
struct Part {
  RegionPtr region;
  std::span<const Box> boxes;
};

// The summary phase's buffers.
struct SummaryBuffers {
  PartLabels label;                                       // connected group of each box
  PairSweep sweep;                                        // the grouping's sweep
  BoxList grouped;                                        // a candidate's boxes, group by group
  boost::container::small_vector<std::size_t, 9> starts;  // where each group starts in it
  std::vector<Part> parts;                                // one candidate's parts
  std::vector<Box> hulls;                                 // their hulls (best-piece)
  std::vector<std::size_t> order;                         // an order of parts or entries
  Point point;                                            // a median being repaired
  std::vector<AgendaItem> entries;                        // the agenda before canonical order
};

// The buffers of a decision's phases, kept from one decision to the next: once grown to the
// largest decision, a decision whose restrictions are boxes allocates nothing but its result
// (docs/benchmarks.md). A workspace serves one decision at a time — give each thread its own;
// ActionSelector::decide without one makes a fresh one for the call. It holds no region past a
// decision, and gives back what a decision far larger than a paper-sized one made it grow.
class Workspace {
 public:
  Proposals proposed;
  ProposalBuffers proposal_buffers;
  Restricted restricted;
  SummaryBuffers summary;
  std::vector<std::size_t> group_of;  // the clone groups of the agenda (aggregate)

  // Drops every region held and gives back buffers grown past a paper-sized decision.
  void release();

 private:
  friend class ActionSelector;
  bool busy_ = false;  // a decision is using it (a selector that decides must not pass it on)
};

}  // namespace intervote
