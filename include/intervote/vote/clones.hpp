#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/vote/ballot.hpp"
#include "intervote/vote/tie_break.hpp"
#include "intervote/vote/voting_rule.hpp"

namespace intervote {

class Rng;

// How the pieces of one split proposal take part in the vote (docs/design.md §3.3: Borda rewards
// clones). count: every piece is a candidate (the paper). best: a proposal's pieces compete as
// one candidate standing, on each ballot, where its best-ranked piece stands. share: as one
// candidate standing at the mean place of its pieces (the pieces share one candidate's place).
// With best and share the rule elects a proposal, then the same rule, on the ballots restricted
// to that proposal's pieces, elects the piece. Measures (approval, range) of a group: the least
// of its pieces' (best), their mean (share).
enum class Clones { count, best, share };

Clones parse_clones(std::string_view s, const std::string& field);
std::string_view to_string(Clones c);

struct CloneVote {
  // One score per agenda entry; with best and share, the score of the entry's proposal.
  std::vector<double> scores;
  std::optional<std::size_t> winner;
};

// The vote over n = group_of.size() agenda entries, entry i belonging to proposal group_of[i]
// (groups numbered 0.. in any order). Ties among equal best scores go to `tb`.
CloneVote vote_with_clones(const VotingRule& rule, Clones clones,
                           const std::vector<Ballot>& ballots,
                           const std::vector<std::vector<double>>& measures,
                           const std::vector<std::size_t>& group_of, TieBreak tb, Rng& rng);

}  // namespace intervote
