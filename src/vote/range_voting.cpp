#include "intervote/vote/range_voting.hpp"

#include <algorithm>

namespace intervote {

std::vector<double> RangeVoting::tally(const Profile& p) const {
  std::vector<double> s(p.alternatives, 0.0);
  for (const std::vector<double>& m : *p.measures) {
    const double worst = m.empty() ? 0.0 : *std::max_element(m.begin(), m.end());
    if (!(worst > 0)) continue;  // every alternative as good: no say
    for (std::size_t a = 0; a < p.alternatives; ++a)
      s[a] += m[a] / worst;
  }
  return s;
}

}  // namespace intervote
