#pragma once

#include <memory>
#include <vector>

#include "intervote/pipeline/behavior.hpp"
#include "intervote/region/region.hpp"

namespace intervote {

// The whole domain under every restriction of every behaviour (or only the hard ones), in
// behaviour order: the actions no restriction forbids, exactly as an alternative is restricted.
RegionPtr feasible_region(const std::shared_ptr<const Domain>& domain,
                          const std::vector<Behavior>& behaviors, bool hard_only = false);

}  // namespace intervote
