#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Nanson: Inverse Borda on the remaining alternatives, round after round; every alternative with
// a total worse than the mean leaves, until all remaining tie. An alternative scores the rounds
// it survived; the last ones standing win. Elects a Condorcet winner whenever there is one.
class Nanson final : public VotingRule {
 public:
  explicit Nanson(Ties ties = Ties::average) : ties_(ties) {}
  std::string_view name() const override { return "nanson"; }
  Parameters parameters() const override { return {{"ties", std::string(to_string(ties_))}}; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
  Ties ties_;
};

}  // namespace intervote
