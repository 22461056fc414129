#include "intervote/vote/plurality.hpp"

namespace intervote {

std::vector<double> Plurality::tally(const Profile& p) const {
  std::vector<double> s(p.alternatives, 0.0);
  for (const Ballot& b : p.ballots) {
    if (b.empty()) continue;
    const std::span<const std::size_t> first = b.group(0);
    for (std::size_t a : first)
      s[a] += 1.0 / static_cast<double>(first.size());
  }
  return s;
}

}  // namespace intervote
