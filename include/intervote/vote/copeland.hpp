#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Copeland: an alternative scores 1 for each alternative it beats head to head (more ballots
// rank it strictly above than below) and 1/2 for each head-to-head tie; the most win. Elects a
// Condorcet winner whenever there is one.
class Copeland final : public VotingRule {
 public:
  std::string_view name() const override { return "copeland"; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
};

}  // namespace intervote
