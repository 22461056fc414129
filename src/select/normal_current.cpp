#include <cmath>

#include "intervote/random.hpp"
#include "intervote/select/point_selectors.hpp"

namespace intervote {

namespace {

// Uniform on the interval (along the arc on a circle).
double uniform_in(const Component& c, const Interval& v, Rng& rng) {
  return wrap(c, v.lo + width(c, v) * rng.uniform());
}

}  // namespace

NormalCurrentSelector::NormalCurrentSelector(double sigma, std::int64_t budget,
                                             std::string_view centre)
    : sigma_(sigma) {
  if (!(sigma > 0) || !std::isfinite(sigma)) throw InputError("sigma", "must be a positive number");
  if (budget < 1 || budget > 1000000000) throw InputError("budget", "must be in [1, 1e9]");
  budget_ = static_cast<int>(budget);
  if (centre == "component")
    centre_ = Centre::component;
  else if (centre != "point")
    throw InputError("centre", "unknown value '" + std::string(centre) + "' (point, component)");
}

std::optional<Point> NormalCurrentSelector::select_per_component(const SelectionContext& ctx,
                                                                 Rng& rng) const {
  const Domain& d = ctx.region.domain();
  const Point& c = *ctx.current;
  Point p(d.size());
  // One draw of component i: normal around the current value restricted to the hull's interval
  // when it lies there (that value after `budget` rejections), else uniform in the interval.
  const auto draw = [&](std::size_t i) {
    const Interval& v = ctx.hull[i];
    if (v.degenerate()) return v.lo;
    if (!contains(d[i], v, c[i])) return uniform_in(d[i], v, rng);
    for (int attempt = 0; attempt < budget_; ++attempt)
      if (const double x = wrap(d[i], c[i] + sigma_ * d[i].width() * rng.normal());
          contains(d[i], v, x))
        return x;
    return c[i];
  };
  if (ctx.region.is_box()) {
    for (std::size_t i = 0; i < d.size(); ++i)
      p[i] = draw(i);
    return p;
  }
  for (int attempt = 0; attempt < budget_; ++attempt) {
    for (std::size_t i = 0; i < d.size(); ++i)
      p[i] = draw(i);
    if (ctx.region.contains(p)) return p;
  }
  return UniformSelector{}.select(ctx, rng);
}

std::optional<Point> NormalCurrentSelector::select(const SelectionContext& ctx, Rng& rng) const {
  if (ctx.region.empty()) return std::nullopt;
  if (centre_ == Centre::component && ctx.current) return select_per_component(ctx, rng);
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
