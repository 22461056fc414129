#include "intervote/ballot.hpp"

#include <algorithm>
#include <numeric>

#include "intervote/measure.hpp"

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
  Ballot out;  // sorted in place: no other buffer
  auto& idx = out.ranked_;
  idx.resize(measures.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  // (measure, index) is a total order: std::sort is deterministic and needs no buffer.
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return measures[a] < measures[b] || (measures[a] == measures[b] && a < b);
  });
  // Close each group, then put it in agenda order.
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= idx.size(); ++k)
    if (k == idx.size() || !tie(measures[idx[k]], measures[idx[begin]])) {
      std::sort(idx.begin() + static_cast<std::ptrdiff_t>(begin),
                idx.begin() + static_cast<std::ptrdiff_t>(k));
      out.ends_.push_back(k);
      begin = k;
    }
  return out;
}

}  // namespace intervote
