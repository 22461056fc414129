#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "intervote/pipeline/behavior.hpp"
#include "intervote/pipeline/decision.hpp"
#include "intervote/pipeline/options.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/pipeline/workspace.hpp"
#include "intervote/vote/clones.hpp"

namespace intervote {

class PointSelector;
class Rng;
class VotingRule;

// The phases of Algorithm 1 after `propose` (propose.hpp), one function each: what
// ActionSelector::decide runs in order, exposed so that each can be reused or timed alone
// (benchmarks/workload_benchmark.cpp). Each reads the earlier phases' results and writes only
// its own; the buffers they keep between decisions live in a Workspace (workspace.hpp).

// 2. restrict: every behaviour's restrictions, in order, on every candidate's box; vetoes get
// one entry per restriction. A candidate stays a list of boxes, cut in place by the box algebra,
// while the restrictions have a box form, so that no region is built only to be cut again; the
// first restriction without one turns it into a BoxRegion and applies itself to that. Throws
// LimitError when more than `cap` cells are held at once.
void restrict_candidates(const std::shared_ptr<const Domain>& domain,
                         const std::vector<Candidate>& candidates,
                         const std::vector<Behavior>& behaviors, std::size_t cap, Restricted& out,
                         std::vector<Veto>& vetoes);

// 3. summarise: the non-empty candidates become agenda entries under the split policy (and the
// `before` transform), in canonical order with their piece numbers. Throws LimitError past
// `o.agenda_cap` entries.
std::vector<AgendaItem> summarise(const std::shared_ptr<const Domain>& domain, const Options& o,
                                  const Proposals& proposed, const Restricted& restricted,
                                  const std::vector<Behavior>& behaviors,
                                  const std::optional<Point>& current, SummaryBuffers& buffers);

// 4. elicit: every behaviour measures every agenda entry and ranks the agenda by its measure.
// Throws LimitError past kMaxMeasures (behaviours × entries), before allocating them.
void elicit(const Domain& d, const PreferenceOptions& pref, const Proposals& proposed,
            const std::vector<AgendaItem>& agenda, std::vector<std::vector<double>>& measures,
            std::vector<Ballot>& ballots);

// 5. aggregate: the vote over the ballots, the pieces of one proposal forming one group for the
// clone policy (`group_of` holds each entry's group).
CloneVote aggregate(const VotingRule& rule, const VoteOptions& vote,
                    const std::vector<AgendaItem>& agenda, std::size_t behaviors,
                    const std::vector<Ballot>& ballots,
                    const std::vector<std::vector<double>>& measures,
                    std::vector<std::size_t>& group_of, Rng& rng);

// What the select phase reads besides the vote's result.
struct Selection {
  const PointSelector& selector;
  const VotingRule& rule;  // which way scores win, for the next best
  TieBreak tiebreak;
  const Proposals& proposed;
  const std::vector<Behavior>& behaviors;
  const std::optional<Point>& current;
  const PreferenceOptions& preference;
  WholeCircleMedian median_whole_circle = WholeCircleMedian::midpoint;
};

// 6. select: a point inside the exact winning region. An undecided winner (a paved piece in which
// no point is found: perhaps empty) where the selector finds no point either yields to the next
// best score, by the same tie-break, until a point is found; `winner` is updated to the entry
// the action came from (left as it was when no point is found).
std::optional<Point> select_action(const Selection& s, const std::vector<AgendaItem>& agenda,
                                   const std::vector<double>& scores, std::size_t& winner,
                                   Rng& rng);

}  // namespace intervote
