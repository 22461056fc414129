#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Schulze (beatpath, winning votes): d[a][b] ballots rank a strictly above b; a link a -> b has
// strength d[a][b] when d[a][b] > d[b][a]; p[a][b] is the strength of the strongest path (the
// widest, by Floyd-Warshall). An alternative scores the number of b with p[a][b] > p[b][a]; the
// most win, and the Schulze winners are those that no one beats (score n - 1 when unique).
class Schulze final : public VotingRule {
 public:
  std::string_view name() const override { return "schulze"; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
};

}  // namespace intervote
