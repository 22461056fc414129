#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::optional<Point> UniformSelector::select(const SelectionContext& ctx, Rng& rng) const {
  if (ctx.region.empty()) return std::nullopt;
  if (auto p = ctx.region.sample(rng)) return p;
  return MedianSelector{}.select(ctx, rng);
}

}  // namespace intervote
