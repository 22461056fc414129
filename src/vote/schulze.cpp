#include "intervote/vote/schulze.hpp"

#include <algorithm>

#include "pairwise.hpp"

namespace intervote {

std::vector<double> Schulze::tally(const Profile& p) const {
  const std::size_t n = p.alternatives;
  const auto d = detail::pairwise(p);
  std::vector<std::vector<double>> w(n, std::vector<double>(n, 0.0));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && d[a][b] > d[b][a]) w[a][b] = d[a][b];
  // Widest paths.
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b)
        if (a != b && a != k && b != k) w[a][b] = std::max(w[a][b], std::min(w[a][k], w[k][b]));
  std::vector<double> s(n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && w[a][b] > w[b][a]) s[a] += 1;
  return s;
}

}  // namespace intervote
