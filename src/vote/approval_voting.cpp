#include "intervote/vote/approval_voting.hpp"

#include <cmath>

#include "intervote/error.hpp"

namespace intervote {

ApprovalVoting::ApprovalVoting(double threshold) : threshold_(threshold) {
  if (!(threshold >= 0)) throw InputError("approval", "must be a number >= 0");
  if (!std::isfinite(threshold)) throw InputError("approval", "must be a finite number >= 0");
}

std::vector<double> ApprovalVoting::tally(const Profile& p) const {
  std::vector<double> s(p.alternatives, 0.0);
  for (const std::vector<double>& m : *p.measures)
    for (std::size_t a = 0; a < p.alternatives; ++a)
      if (m[a] <= threshold_) s[a] += 1;
  return s;
}

}  // namespace intervote
