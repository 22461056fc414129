#include <limits>

#include "intervote/region/median.hpp"
#include "intervote/restriction/distances.hpp"
#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::optional<Point> ChebyshevSelector::select(const SelectionContext& ctx, Rng& rng) const {
  if (ctx.region.empty()) return std::nullopt;
  const Domain& d = ctx.region.domain();
  std::vector<const Restriction*> all;
  for (const Behavior& b : ctx.behaviors)
    for (const RestrictionPtr& r : b.restrictions)
      all.push_back(r.get());
  if (all.empty()) return MedianSelector{}.select(ctx, rng);
  auto depth = [&](const Point& p) {
    double m = std::numeric_limits<double>::infinity();
    for (const Restriction* r : all)
      m = std::min(m, clearance(*r, d, p));
    return m;
  };
  std::optional<Point> best;
  double best_depth = -1;
  auto consider = [&](const Point& p) {
    if (!ctx.region.contains(p)) return;
    const double v = depth(p);
    if (v > best_depth) {
      best_depth = v;
      best = p;
    }
  };
  for (const RegionPtr& cell : ctx.region.cells()) {
    const Box h = cell->hull();
    if (const auto c = cell->centre()) consider(*c);  // a convex cell's deepest point
    consider(midpoint(d, h));
    for_each_grid_point(d, h, grid_, consider);
  }
  if (!best) return median_point(ctx.region, ctx.hull);
  return best;
}

}  // namespace intervote
