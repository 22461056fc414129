#include "intervote/vote/nanson.hpp"

#include "elimination.hpp"

namespace intervote {

std::vector<double> Nanson::tally(const Profile& p) const {
  return detail::eliminate(p, ties_,
                           [](const std::vector<double>& t, const std::vector<bool>& live) {
                             double sum = 0, count = 0;
                             for (std::size_t a = 0; a < t.size(); ++a)
                               if (live[a]) {
                                 sum += t[a];
                                 count += 1;
                               }
                             // Worse than the mean: an Inverse Borda total above it (compared as t
                             // * count > sum, exact for the half-integer totals Borda gives).
                             std::vector<bool> out(t.size(), false);
                             for (std::size_t a = 0; a < t.size(); ++a)
                               out[a] = live[a] && t[a] * count > sum;
                             return out;
                           });
}

}  // namespace intervote
