#include "elimination.hpp"

#include "intervote/vote/inverse_borda.hpp"

namespace intervote::detail {

std::vector<double> eliminate(
    const Profile& p, Ties ties,
    const std::function<std::vector<bool>(const std::vector<double>& totals,
                                          const std::vector<bool>& live)>& leaves) {
  const std::size_t n = p.alternatives;
  const InverseBorda borda(ties);
  std::vector<bool> live(n, true);
  std::vector<double> survived(n, 0.0);
  for (std::size_t remaining = n; remaining > 1;) {
    std::vector<double> totals(n, 0.0);
    for (const Ballot& b : p.ballots)
      borda.add_points(b, &live, totals);
    const std::vector<bool> out = leaves(totals, live);
    std::size_t leaving = 0;
    for (std::size_t a = 0; a < n; ++a)
      leaving += live[a] && out[a] ? 1 : 0;
    if (leaving == 0 || leaving == remaining) break;  // all tie: they win together
    for (std::size_t a = 0; a < n; ++a)
      if (live[a] && out[a]) live[a] = false;
    remaining -= leaving;
    for (std::size_t a = 0; a < n; ++a)
      if (live[a]) survived[a] += 1;
  }
  return survived;
}

}  // namespace intervote::detail
