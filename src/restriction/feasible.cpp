#include "intervote/restriction/feasible.hpp"

#include "intervote/region/box_region.hpp"

namespace intervote {

RegionPtr feasible_region(const std::shared_ptr<const Domain>& domain,
                          const std::vector<Behavior>& behaviors, bool hard_only) {
  const Domain& d = *domain;
  Box all(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    all[i] = {d[i].min, d[i].max};
  RegionPtr region = std::make_shared<BoxRegion>(domain, all);
  for (const Behavior& b : behaviors)
    for (std::size_t k = 0; k < b.restrictions.size(); ++k) {
      const bool soft = k < b.soft.size() && b.soft[k] > 0;
      if (!(hard_only && soft)) region = b.restrictions[k]->apply(region);
    }
  return region;
}

}  // namespace intervote
