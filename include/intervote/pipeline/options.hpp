#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/select/point_selector.hpp"
#include "intervote/vote/clones.hpp"
#include "intervote/vote/measure.hpp"
#include "intervote/vote/tie_break.hpp"
#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// How restricted alternatives become agenda entries (docs/design.md §3.3).
// pieces: each connected piece (the paper); boxes: each box of the box decomposition;
// whole: one entry per proposal, possibly non-convex; best-piece: only the piece its proposer
// ranks first.
enum class SplitPolicy { pieces, boxes, whole, best_piece };
// intervals: proposals as given; discrete: each proposed interval replaced by its midpoint.
enum class AlternativeForm { intervals, discrete };
// How indifference is proposed: domain (the whole component, left out of the measure),
// current (replaced by the current value, which the behaviour then prefers), joker (completed
// by the Cartesian product with the other alternatives' values on that component).
enum class Indifference { domain, current, joker };
// none, or median: each agenda entry replaced by its median point before the vote.
enum class BeforeVote { none, median };

class Arbiter;

// The defaults, one shared object each: Inverse Borda with average ties, the median selector.
std::shared_ptr<const VotingRule> default_voting_rule();
std::shared_ptr<const PointSelector> default_point_selector();

struct VoteOptions {
  // The voting rule (vote/*.hpp, or one of the user's): its parameters (ties, approval's
  // threshold, ...) are its constructor's. ActionSelector refuses a null one.
  std::shared_ptr<const VotingRule> rule = default_voting_rule();
  // How the pieces of a split proposal vote (clones.hpp); the paper counts every piece.
  Clones clones = Clones::count;
  TieBreak tiebreak = TieBreak::random;
  // Seeds the decision's generator: tie-break and point selection draw from it.
  std::uint64_t seed = 0;
};

struct SelectOptions {
  // The point selector (point_selectors.hpp, a solver's such as intervote::nlopt's consensus, or
  // one of the user's): its parameters (sigma, budget, ...) are its constructor's.
  // ActionSelector refuses a null one.
  std::shared_ptr<const PointSelector> method = default_point_selector();
};

struct Options {
  AlternativeForm alternatives = AlternativeForm::intervals;
  Indifference indifference = Indifference::domain;
  BeforeVote before = BeforeVote::none;
  WholeCircleMedian median_whole_circle = WholeCircleMedian::midpoint;
  SplitPolicy split = SplitPolicy::pieces;
  // An empty agenda selects fallback_point() (soft restrictions relaxed) instead of locking.
  bool fallback = false;
  // A non-voting baseline (arbiters.hpp: priority, fusion, context-steering, damn, or one of the
  // user's) decides instead of the vote; null: the vote.
  std::shared_ptr<const Arbiter> baseline;
  PreferenceOptions preference;
  VoteOptions vote;
  SelectOptions select;
  // Most boxes (or other cells) held at once while restricting, and most agenda entries;
  // past it the decision throws LimitError.
  std::size_t agenda_cap = 100000;
};

// Most measures one decision elicits (behaviours x agenda entries): ballots and measures grow
// with the product, so past it (e.g. 10 000 behaviours over 10 000 entries) the decision throws
// LimitError before allocating them instead of taking gigabytes.
inline constexpr std::size_t kMaxMeasures = std::size_t{1} << 22;

// The paper's six methods (Table 2, docs/design.md §5): no-indiff-1, no-indiff-2, product,
// median-before, median-after, one-of-result. Throws InputError on `field` if unknown.
Options preset(std::string_view name, const std::string& field = "method");
std::vector<std::string_view> preset_names();

SplitPolicy parse_split(std::string_view s, const std::string& field);
AlternativeForm parse_alternative_form(std::string_view s, const std::string& field);
Indifference parse_indifference(std::string_view s, const std::string& field);
BeforeVote parse_before_vote(std::string_view s, const std::string& field);
WholeCircleMedian parse_whole_circle_median(std::string_view s, const std::string& field);
std::string_view to_string(SplitPolicy p);
std::string_view to_string(AlternativeForm f);
std::string_view to_string(Indifference i);
std::string_view to_string(BeforeVote b);
std::string_view to_string(WholeCircleMedian m);

}  // namespace intervote
