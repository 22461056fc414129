#pragma once

#include "intervote/voting_rule.hpp"

namespace intervote {

// The paper's rule (§3.4): 1 point for the best alternative, 2 for the next, …; the least total
// wins. Tied alternatives share positions as `Ties` says.
class InverseBorda final : public VotingRule {
 public:
  explicit InverseBorda(Ties ties = Ties::average) : ties_(ties) {}

  std::string_view name() const override { return "inverse-borda"; }
  std::vector<double> scores(const std::vector<Ballot>& ballots,
                             std::size_t alternatives) const override;
  bool lower_wins() const override { return true; }

 private:
  Ties ties_;
};

}  // namespace intervote
