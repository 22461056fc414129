#include "intervote/inverse_borda.hpp"

#include "intervote/error.hpp"

namespace intervote {

std::vector<double> InverseBorda::scores(const std::vector<Ballot>& ballots,
                                         std::size_t alternatives) const {
  std::vector<double> s(alternatives, 0.0);
  for (std::size_t b = 0; b < ballots.size(); ++b) {
    std::size_t position = 1;  // first position the next group occupies
    std::size_t rank = 1;      // dense rank of the next group
    std::size_t counted = 0;
    for (const auto& group : ballots[b].order) {
      const double k = static_cast<double>(group.size());
      double points = 0;
      switch (ties_) {
        case Ties::average:
          points = static_cast<double>(position) + (k - 1) / 2;
          break;
        case Ties::min:
          points = static_cast<double>(position);
          break;
        case Ties::dense:
          points = static_cast<double>(rank);
          break;
      }
      for (std::size_t a : group) {
        if (a >= alternatives)
          throw InputError(
              "ballots[" + std::to_string(b) + "]",
              "ranks alternative " + std::to_string(a) + " of " + std::to_string(alternatives));
        s[a] += points;
      }
      position += group.size();
      counted += group.size();
      ++rank;
    }
    if (counted != alternatives)
      throw InputError("ballots[" + std::to_string(b) + "]", "ranks " + std::to_string(counted) +
                                                                 " alternatives, not " +
                                                                 std::to_string(alternatives));
  }
  return s;
}

}  // namespace intervote
