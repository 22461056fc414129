#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Approval: each behaviour approves the alternatives whose measure is at most `threshold`
// (measures are normalised distances, 0 for an alternative that is the behaviour's wish); the
// most approvals win. Needs the decision's measures (not available to explicit ballots).
class ApprovalVoting final : public VotingRule {
 public:
  explicit ApprovalVoting(double threshold) : threshold_(threshold) {}
  std::string_view name() const override { return "approval"; }
  bool needs_measures() const override { return true; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
  double threshold_;
};

}  // namespace intervote
