#pragma once

// What the head-to-head rules share.

#include <cstddef>
#include <vector>

#include "intervote/vote/voting_rule.hpp"

namespace intervote::detail {

// d[a][b]: the ballots that rank a strictly above b (a tie in a ballot counts for neither).
std::vector<std::vector<double>> pairwise(const Profile& p);

}  // namespace intervote::detail
