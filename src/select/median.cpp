#include "intervote/region/median.hpp"
#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::optional<Point> MedianSelector::select(const SelectionContext& ctx, Rng&) const {
  const bool at_current =
      ctx.median_whole_circle == WholeCircleMedian::current && ctx.current.has_value();
  return median_point(ctx.region, ctx.hull, at_current ? &*ctx.current : nullptr);
}

}  // namespace intervote
