#include "intervote/ballot.hpp"

#include <algorithm>
#include <numeric>

#include "intervote/detail/small_vector.hpp"

#include "intervote/measure.hpp"

namespace intervote {

Ballot rank_by_measure(const std::vector<double>& measures) {
  boost::container::small_vector<std::size_t, 32> idx(measures.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  // (measure, index) is a total order: std::sort is deterministic and needs no buffer.
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return measures[a] < measures[b] || (measures[a] == measures[b] && a < b);
  });
  // Group ends first, so the ballot allocates once per group and never regrows.
  boost::container::small_vector<std::size_t, 32> ends;
  double group_first = idx.empty() ? 0.0 : measures[idx[0]];
  for (std::size_t k = 1; k < idx.size(); ++k)
    if (!tie(measures[idx[k]], group_first)) {
      ends.push_back(k);
      group_first = measures[idx[k]];
    }
  if (!idx.empty()) ends.push_back(idx.size());
  Ballot b;
  b.order.reserve(ends.size());
  std::size_t begin = 0;
  for (std::size_t end : ends) {
    b.order.emplace_back(idx.begin() + static_cast<std::ptrdiff_t>(begin),
                         idx.begin() + static_cast<std::ptrdiff_t>(end));
    std::sort(b.order.back().begin(), b.order.back().end());
    begin = end;
  }
  return b;
}

}  // namespace intervote
