#include "intervote/plurality.hpp"

namespace intervote {

std::vector<double> Plurality::tally(const Profile& p) const {
  std::vector<double> s(p.alternatives, 0.0);
  for (const Ballot& b : p.ballots) {
    if (b.order.empty()) continue;
    const auto& first = b.order.front();
    for (std::size_t a : first)
      s[a] += 1.0 / static_cast<double>(first.size());
  }
  return s;
}

}  // namespace intervote
