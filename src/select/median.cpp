#include "intervote/select/point_selectors.hpp"
#include "intervote/pipeline/propose.hpp"

namespace intervote {

std::optional<Point> MedianSelector::select(const SelectionContext& ctx, Rng&) const {
  return median_point(ctx.region, ctx.hull);
}

}  // namespace intervote
