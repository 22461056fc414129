#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/region/region.hpp"
#include "intervote/vote/ballot.hpp"

namespace intervote {

// One agenda alternative: a piece of a restricted proposal, with its provenance.
struct AgendaItem {
  std::size_t behavior = 0;  // index of the proposing behaviour
  std::size_t proposal = 0;  // which of its proposals
  std::size_t piece = 0;     // which piece of that proposal, in canonical order
  RegionPtr region;          // the exact region
  Box hull;                  // its interval hull: what the behaviours rank
};

// What one restriction did: how many alternatives it emptied. Restrictions apply in behaviour
// order, then in their own order, so each removal is counted once, by the restriction that
// removed the last of the alternative (as Nav2's DWB counts vetoes per critic).
struct Veto {
  std::size_t behavior = 0;
  std::size_t restriction = 0;
  std::size_t removed = 0;
};

// Everything one run of Algorithm 1 produced. An empty agenda is a locked decision:
// no winner, no action.
struct Decision {
  std::vector<AgendaItem> agenda;             // canonical order (docs/design.md §3.3)
  std::vector<Ballot> ballots;                // one per behaviour, in behaviour order
  std::vector<std::vector<double>> measures;  // measures[b][i]: behaviour b's measure of item i
  std::vector<double> scores;                 // scores[i] belongs to agenda[i]
  // The best score (by the tie-break among equals); when it is an undecided piece in which no
  // point is found, the next best that gives one (the action's entry).
  std::optional<std::size_t> winner;
  std::optional<Point> action;
  std::vector<Veto> vetoes;  // one per restriction, in application order
  // Agenda entries that are neither proved non-empty nor proved empty (pieces of a paving that
  // gave no witness point within its budget; kept by default, see PavingOptions).
  std::size_t undecided = 0;
  // The agenda was empty and the action is the fallback's (Options::fallback).
  bool fallback = false;

  bool locked() const { return !action.has_value(); }
};

}  // namespace intervote
