#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/vote/ballot.hpp"

namespace intervote {

// How a ballot's tied alternatives share the positions they occupy.
// average: the mean of the positions (each ballot hands out the same total); min: competition
// ranking 1-2-2-4; dense: 1-2-2-3.
enum class Ties { average, min, dense };

// What a rule counts: complete non-strict ballots over `alternatives` alternatives and, when the
// ballots come from a decision, the measures behind them (measures[b][a], smaller is better).
struct Profile {
  const std::vector<Ballot>& ballots;
  std::size_t alternatives = 0;
  const std::vector<std::vector<double>>* measures = nullptr;
};

// Turns ballots into one score per alternative. The winner is the best score; equal best
// scores go to the tie-break.
class VotingRule {
 public:
  virtual ~VotingRule() = default;
  virtual std::string_view name() const = 0;
  // One score per alternative. Throws InputError naming the ballot when one does not rank every
  // alternative exactly once, and when the rule needs measures the profile does not have.
  std::vector<double> scores(const Profile& p) const;
  std::vector<double> scores(const std::vector<Ballot>& ballots, std::size_t alternatives) const {
    return scores(Profile{ballots, alternatives});
  }
  // True when the least score wins (Inverse Borda).
  virtual bool lower_wins() const = 0;
  // True when the rule reads the measures behind the ballots (approval, range).
  virtual bool needs_measures() const { return false; }

 private:
  // The scores of checked ballots.
  virtual std::vector<double> tally(const Profile& p) const = 0;
};

// The rules by name (docs/scenario-format.md): inverse-borda, plurality, approval, range,
// copeland, schulze, kemeny, baldwin, nanson. `approval` is the approval rule's threshold (a
// behaviour approves the alternatives whose measure is at most it). Throws InputError on `field`
// if the name is unknown.
std::unique_ptr<VotingRule> make_voting_rule(std::string_view name, Ties ties, double approval,
                                             const std::string& field = "vote.rule");
// The names make_voting_rule knows.
std::vector<std::string_view> voting_rule_names();

Ties parse_ties(std::string_view s, const std::string& field);
std::string_view to_string(Ties t);

}  // namespace intervote
