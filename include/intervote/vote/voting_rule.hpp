#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/parameters.hpp"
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
  // The rule's parameters as its constructor took them (e.g. ties = average), by the names a
  // registry builds it from; none by default.
  virtual Parameters parameters() const { return {}; }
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

Ties parse_ties(std::string_view s, const std::string& field);
std::string_view to_string(Ties t);

}  // namespace intervote
