#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Kemeny-Young, exact: the rankings that disagree least with the ballots (a pair ranked a over b
// costs the ballots that rank b strictly over a). An alternative scores the extra disagreement
// of the best ranking that puts it first: 0 for every Kemeny winner; the least wins. Dynamic
// programming over subsets, O(2^n n^2): refused (LimitError) above kMaxAlternatives.
class Kemeny final : public VotingRule {
 public:
  static constexpr std::size_t kMaxAlternatives = 16;
  std::string_view name() const override { return "kemeny"; }
  bool lower_wins() const override { return true; }

 private:
  std::vector<double> tally(const Profile& p) const override;
};

}  // namespace intervote
