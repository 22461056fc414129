#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Plurality: a point for each ballot's first choice; alternatives tied first on a ballot share
// its point (1/k each). The most points win.
class Plurality final : public VotingRule {
 public:
  std::string_view name() const override { return "plurality"; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
};

}  // namespace intervote
