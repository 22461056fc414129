#include "intervote/vote/baldwin.hpp"

#include <algorithm>

#include "elimination.hpp"

namespace intervote {

std::vector<double> Baldwin::tally(const Profile& p) const {
  return detail::eliminate(p, ties_,
                           [](const std::vector<double>& t, const std::vector<bool>& live) {
                             double worst = -1;
                             for (std::size_t a = 0; a < t.size(); ++a)
                               if (live[a]) worst = std::max(worst, t[a]);
                             std::vector<bool> out(t.size(), false);
                             for (std::size_t a = 0; a < t.size(); ++a)
                               out[a] = live[a] && t[a] == worst;
                             return out;
                           });
}

}  // namespace intervote
