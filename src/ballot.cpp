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
  Ballot b;
  double group_first = 0;
  for (std::size_t i : idx) {
    if (b.order.empty() || !tie(measures[i], group_first)) {
      b.order.emplace_back();
      group_first = measures[i];
    }
    b.order.back().push_back(i);
  }
  for (auto& g : b.order)
    std::sort(g.begin(), g.end());
  return b;
}

}  // namespace intervote
