#include "pairwise.hpp"

namespace intervote::detail {

std::vector<std::vector<double>> pairwise(const Profile& p) {
  const std::size_t n = p.alternatives;
  std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
  std::vector<std::size_t> group(n);
  for (const Ballot& b : p.ballots) {
    for (std::size_t g = 0; g < b.groups(); ++g)
      for (std::size_t a : b.group(g))
        group[a] = g;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t c = 0; c < n; ++c)
        if (group[a] < group[c]) d[a][c] += 1;
  }
  return d;
}

}  // namespace intervote::detail
