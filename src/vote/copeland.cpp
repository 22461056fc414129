#include "intervote/vote/copeland.hpp"

#include "pairwise.hpp"

namespace intervote {

std::vector<double> Copeland::tally(const Profile& p) const {
  const auto d = detail::pairwise(p);
  std::vector<double> s(p.alternatives, 0.0);
  for (std::size_t a = 0; a < p.alternatives; ++a)
    for (std::size_t b = 0; b < p.alternatives; ++b)
      if (a != b) s[a] += d[a][b] > d[b][a] ? 1.0 : d[a][b] == d[b][a] ? 0.5 : 0.0;
  return s;
}

}  // namespace intervote
