#include "intervote/vote/inverse_borda.hpp"

namespace intervote {

void InverseBorda::add_points(const Ballot& ballot, const std::vector<bool>* live,
                              std::vector<double>& s) const {
  auto alive = [live](std::size_t a) { return live == nullptr || (*live)[a]; };
  std::size_t position = 1;  // first position the next group occupies
  std::size_t rank = 1;      // dense rank of the next group
  for (std::size_t g = 0; g < ballot.groups(); ++g) {
    const std::span<const std::size_t> group = ballot.group(g);
    std::size_t k = 0;
    for (std::size_t a : group)
      k += alive(a) ? 1 : 0;
    if (k == 0) continue;
    double points = 0;
    switch (ties_) {
      case Ties::average:
        points = static_cast<double>(position) + static_cast<double>(k - 1) / 2;
        break;
      case Ties::min:
        points = static_cast<double>(position);
        break;
      case Ties::dense:
        points = static_cast<double>(rank);
        break;
    }
    for (std::size_t a : group)
      if (alive(a)) s[a] += points;
    position += k;
    ++rank;
  }
}

std::vector<double> InverseBorda::tally(const Profile& p) const {
  std::vector<double> s(p.alternatives, 0.0);
  for (const Ballot& b : p.ballots)
    add_points(b, nullptr, s);
  return s;
}

}  // namespace intervote
