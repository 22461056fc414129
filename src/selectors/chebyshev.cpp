#include <limits>

#include "intervote/point_selectors.hpp"
#include "intervote/propose.hpp"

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
      m = std::min(m, r->clearance(d, p));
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
    consider(midpoint(d, h));
    // An odometer over grid_ points per component (one point on a degenerate component).
    std::vector<int> at(d.size(), 0);
    Point p(d.size());
    for (bool more = true; more;) {
      for (std::size_t i = 0; i < d.size(); ++i) {
        const double t = grid_ > 1 ? static_cast<double>(at[i]) / (grid_ - 1) : 0.5;
        p[i] = wrap(d[i], h[i].lo + t * width(d[i], h[i]));
      }
      consider(p);
      more = false;
      for (std::size_t i = d.size(); i-- > 0;) {
        if (h[i].degenerate() || ++at[i] == grid_) {
          at[i] = 0;
          continue;
        }
        more = true;
        break;
      }
    }
  }
  if (!best) return median_point(ctx.region, ctx.hull);
  return best;
}

}  // namespace intervote
