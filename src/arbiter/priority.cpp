#include <algorithm>

#include "intervote/arbiter/arbiters.hpp"
#include "intervote/region/median.hpp"
#include "intervote/restriction/feasible.hpp"

namespace intervote {

std::optional<Point> PriorityArbiter::decide(const std::shared_ptr<const Domain>& domain,
                                             const std::vector<Behavior>& behaviors,
                                             const std::optional<Point>& current) const {
  (void)current;
  RegionPtr region = feasible_region(domain, behaviors);
  if (region->empty()) return std::nullopt;
  // The behaviours by rank: the first entry of order_ their name starts with, then input order.
  auto rank = [&](const Behavior& b) {
    for (std::size_t k = 0; k < order_.size(); ++k)
      if (b.name.starts_with(order_[k])) return k;
    return order_.size();
  };
  std::vector<std::size_t> by_rank(behaviors.size());
  for (std::size_t k = 0; k < by_rank.size(); ++k)
    by_rank[k] = k;
  std::stable_sort(by_rank.begin(), by_rank.end(), [&](std::size_t a, std::size_t b) {
    return rank(behaviors[a]) < rank(behaviors[b]);
  });
  for (std::size_t k : by_rank) {
    const Behavior& b = behaviors[k];
    if (b.proposals.empty()) continue;
    const RegionPtr narrowed = region->keep(b.proposals.front().box);
    if (!narrowed->empty()) region = narrowed;  // subsumed where it would leave nothing
  }
  return median_point(*region);
}

}  // namespace intervote
