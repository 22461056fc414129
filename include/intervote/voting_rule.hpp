#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/ballot.hpp"

namespace intervote {

// How a ballot's tied alternatives share the positions they occupy.
// average: the mean of the positions (each ballot hands out the same total); min: competition
// ranking 1-2-2-4; dense: 1-2-2-3.
enum class Ties { average, min, dense };

// Turns ballots into one score per alternative. The winner is the best score; equal best
// scores go to the tie-break.
class VotingRule {
 public:
  virtual ~VotingRule() = default;
  virtual std::string_view name() const = 0;
  // One score per alternative, for `alternatives` alternatives; every ballot ranks all of them.
  virtual std::vector<double> scores(const std::vector<Ballot>& ballots,
                                     std::size_t alternatives) const = 0;
  // True when the least score wins (Inverse Borda).
  virtual bool lower_wins() const = 0;
};

// The rule named `name` ("inverse-borda"); throws InputError on `field` if unknown.
std::unique_ptr<VotingRule> make_voting_rule(std::string_view name, Ties ties,
                                             const std::string& field = "vote.rule");

Ties parse_ties(std::string_view s, const std::string& field);
std::string_view to_string(Ties t);

}  // namespace intervote
