#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Baldwin: Inverse Borda (with the rule's tie policy) on the remaining alternatives, round after
// round; the alternatives with the worst total leave together, unless all remaining tie. An
// alternative scores the rounds it survived; the last ones standing win. Elects a Condorcet
// winner whenever there is one.
class Baldwin final : public VotingRule {
 public:
  explicit Baldwin(Ties ties = Ties::average) : ties_(ties) {}
  std::string_view name() const override { return "baldwin"; }
  Parameters parameters() const override { return {{"ties", std::string(to_string(ties_))}}; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
  Ties ties_;
};

}  // namespace intervote
