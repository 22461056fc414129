#include <cmath>

#include "intervote/random.hpp"
#include "intervote/select/point_selectors.hpp"

namespace intervote {

NormalCurrentSelector::NormalCurrentSelector(double sigma, std::int64_t budget) : sigma_(sigma) {
  if (!(sigma > 0) || !std::isfinite(sigma)) throw InputError("sigma", "must be a positive number");
  if (budget < 1 || budget > 1000000000) throw InputError("budget", "must be in [1, 1e9]");
  budget_ = static_cast<int>(budget);
}

std::optional<Point> NormalCurrentSelector::select(const SelectionContext& ctx, Rng& rng) const {
  if (ctx.region.empty()) return std::nullopt;
  if (!ctx.current || !ctx.region.contains(*ctx.current)) return UniformSelector{}.select(ctx, rng);
  const Domain& d = ctx.region.domain();
  const Point& c = *ctx.current;
  Point p(d.size());
  if (ctx.region.is_box()) {
    // A box is a product of intervals: the normal restricted to it is the product of the
    // normals restricted to each interval, drawn one component at a time.
    for (std::size_t i = 0; i < d.size(); ++i) {
      const Interval& v = ctx.hull[i];
      p[i] = c[i];  // after `budget` rejections: the current value, which lies in v
      if (v.degenerate()) continue;
      for (int attempt = 0; attempt < budget_; ++attempt) {
        const double x = wrap(d[i], c[i] + sigma_ * d[i].width() * rng.normal());
        if (contains(d[i], v, x)) {
          p[i] = x;
          break;
        }
      }
    }
    return p;
  }
  for (int attempt = 0; attempt < budget_; ++attempt) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      // Components the hull pins to one value need no draw.
      p[i] = ctx.hull[i].degenerate() ? ctx.hull[i].lo
                                      : wrap(d[i], c[i] + sigma_ * d[i].width() * rng.normal());
    }
    if (ctx.region.contains(p)) return p;
  }
  p.assign(c.begin(), c.end());  // the current value lies in the region
  return p;
}

}  // namespace intervote
