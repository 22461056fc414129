#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// The paper's rule (§3.4): 1 point for the best alternative, 2 for the next, …; the least total
// wins. Tied alternatives share positions as `Ties` says.
class InverseBorda final : public VotingRule {
 public:
  explicit InverseBorda(Ties ties = Ties::average) : ties_(ties) {}

  std::string_view name() const override { return "inverse-borda"; }
  Parameters parameters() const override { return {{"ties", std::string(to_string(ties_))}}; }
  bool lower_wins() const override { return true; }
  // The points of one ballot restricted to the alternatives with (*live)[a] (the others
  // removed, as elimination rules need; nullptr: all), added to s.
  void add_points(const Ballot& ballot, const std::vector<bool>* live,
                  std::vector<double>& s) const;

 private:
  std::vector<double> tally(const Profile& p) const override;
  Ties ties_;
};

}  // namespace intervote
