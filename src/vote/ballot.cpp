#include "intervote/vote/ballot.hpp"

#include <algorithm>
#include <numeric>

#include "intervote/detail/small_vector.hpp"

#include "intervote/vote/measure.hpp"

namespace intervote {

Ballot::Ballot(const Groups& groups) {
  for (const std::vector<std::size_t>& g : groups)
    add_group(g);
}

void Ballot::add(std::size_t a, bool tied_with_last) {
  ranked_.push_back(a);
  if (tied_with_last && !ends_.empty())
    ends_.back() = ranked_.size();
  else
    ends_.push_back(ranked_.size());
}

void Ballot::add_group(std::span<const std::size_t> group) {
  if (group.empty()) return;
  ranked_.insert(ranked_.end(), group.begin(), group.end());
  ends_.push_back(ranked_.size());
}

Ballot::Groups Ballot::order() const {
  Groups out;
  out.reserve(groups());
  for (std::size_t g = 0; g < groups(); ++g)
    out.emplace_back(group(g).begin(), group(g).end());
  return out;
}

Ballot rank_by_measure(std::span<const double> measures) {
  boost::container::small_vector<std::size_t, 32> idx(measures.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  // (measure, index) is a total order: std::sort is deterministic and needs no buffer.
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return measures[a] < measures[b] || (measures[a] == measures[b] && a < b);
  });
  Ballot out;
  out.add_ranked(
      std::span<std::size_t>(idx.data(), idx.size()),
      [&](std::size_t first, std::size_t a) { return tie(measures[first], measures[a]); });
  return out;
}

}  // namespace intervote
