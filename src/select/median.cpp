#include "intervote/region/median.hpp"
#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::optional<Point> MedianSelector::select(const SelectionContext& ctx, Rng&) const {
  return median_point(ctx.region, ctx.hull);
}

}  // namespace intervote
