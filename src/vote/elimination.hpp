#pragma once

// What Baldwin and Nanson share: Inverse Borda rounds on the remaining alternatives.

#include <functional>
#include <vector>

#include "intervote/vote/voting_rule.hpp"

namespace intervote::detail {

// Runs rounds until every remaining alternative ties: each round scores the remaining ones with
// Inverse Borda (`ties`) and removes those `leaves` marks (given the totals and the live mask).
// Returns the rounds each alternative survived.
std::vector<double> eliminate(
    const Profile& p, Ties ties,
    const std::function<std::vector<bool>(const std::vector<double>& totals,
                                          const std::vector<bool>& live)>& leaves);

}  // namespace intervote::detail
