#include "intervote/vote/approval_voting.hpp"

namespace intervote {

std::vector<double> ApprovalVoting::tally(const Profile& p) const {
  std::vector<double> s(p.alternatives, 0.0);
  for (const std::vector<double>& m : *p.measures)
    for (std::size_t a = 0; a < p.alternatives; ++a)
      if (m[a] <= threshold_) s[a] += 1;
  return s;
}

}  // namespace intervote
