#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::optional<Point> ClosestCurrentSelector::select(const SelectionContext& ctx, Rng& rng) const {
  if (!ctx.current) return MedianSelector{}.select(ctx, rng);
  return ctx.region.nearest(*ctx.current);
}

}  // namespace intervote
