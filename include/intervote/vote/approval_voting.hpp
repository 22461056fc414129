#pragma once

#include "intervote/vote/voting_rule.hpp"

namespace intervote {

// Approval: each behaviour approves the alternatives whose measure is at most `threshold`
// (measures are normalised distances, 0 for an alternative that is the behaviour's wish); the
// most approvals win. Needs the decision's measures (not available to explicit ballots).
class ApprovalVoting final : public VotingRule {
 public:
  static constexpr double kDefaultThreshold = 0.1;
  // Throws InputError on "approval" unless threshold is a finite number >= 0.
  explicit ApprovalVoting(double threshold = kDefaultThreshold);
  std::string_view name() const override { return "approval"; }
  Parameters parameters() const override { return {{"approval", threshold_}}; }
  bool needs_measures() const override { return true; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override;
  double threshold_;
};

}  // namespace intervote
