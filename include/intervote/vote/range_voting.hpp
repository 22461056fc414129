#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Range: each behaviour's measures normalised to [0, 1] by its largest one (all 0 when it
// finds every alternative as good), summed; the least total wins. Needs the decision's
// measures.
class RangeVoting final : public VotingRule {
 public:
  std::string_view name() const override { return "range"; }
  bool needs_measures() const override { return true; }
  bool lower_wins() const override { return true; }

 private:
  std::vector<double> tally(const Profile& p) const override;
};

}  // namespace intervote
