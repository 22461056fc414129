#include "intervote/arbiter/arbiters.hpp"
#include "intervote/restriction/feasible.hpp"

namespace intervote {

std::optional<Point> FusionArbiter::decide(const std::shared_ptr<const Domain>& domain,
                                           const std::vector<Behavior>& behaviors,
                                           const std::optional<Point>& current) const {
  const RegionPtr region = feasible_region(domain, behaviors);
  if (region->empty()) return std::nullopt;
  return region->nearest(detail::fused_wish(*domain, behaviors, current));
}

}  // namespace intervote
