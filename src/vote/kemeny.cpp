#include "intervote/vote/kemeny.hpp"

#include <algorithm>
#include <limits>

#include "intervote/error.hpp"
#include "pairwise.hpp"

namespace intervote {

std::vector<double> Kemeny::tally(const Profile& p) const {
  const std::size_t n = p.alternatives;
  if (n > kMaxAlternatives)
    throw LimitError("kemeny is exact and takes at most " + std::to_string(kMaxAlternatives) +
                     " alternatives (2^n rankings' worth of work); this agenda has " +
                     std::to_string(n));
  if (n == 0) return {};
  const auto d = detail::pairwise(p);
  // first[a][S]: the disagreement of putting a above every alternative of S.
  const std::size_t full = (std::size_t{1} << n) - 1;
  // best[S]: the least disagreement of a ranking of the alternatives in S alone.
  std::vector<double> best(full + 1, 0.0);
  auto above = [&](std::size_t a, std::size_t set) {
    double c = 0;
    for (std::size_t b = 0; b < n; ++b)
      if ((set >> b) & 1U) c += d[b][a];  // ballots ranking b over a, a ranked over b
    return c;
  };
  for (std::size_t set = 1; set <= full; ++set) {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < n; ++a)
      if ((set >> a) & 1U) {
        const std::size_t rest = set & ~(std::size_t{1} << a);
        m = std::min(m, above(a, rest) + best[rest]);
      }
    best[set] = m;
  }
  std::vector<double> s(n);
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t rest = full & ~(std::size_t{1} << a);
    s[a] = above(a, rest) + best[rest] - best[full];
  }
  return s;
}

}  // namespace intervote
