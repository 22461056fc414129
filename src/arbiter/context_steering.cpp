#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "intervote/arbiter/arbiters.hpp"
#include "intervote/restriction/feasible.hpp"

namespace intervote {

std::optional<Point> ContextSteeringArbiter::decide(const std::shared_ptr<const Domain>& domain,
                                                    const std::vector<Behavior>& behaviors,
                                                    const std::optional<Point>& current) const {
  const Domain& d = *domain;
  const RegionPtr region = feasible_region(domain, behaviors);
  if (region->empty() || slots_ < 3) return std::nullopt;
  std::size_t axis = 0;
  for (std::size_t i = d.size(); i-- > 0;)
    if (d[i].circular) axis = i;
  const Component& c = d[axis];
  Point x = detail::fused_wish(d, behaviors, current);
  const std::size_t n = slots_;
  // A slot's value: its centre on the circle (on a line: n points from min to max).
  auto value = [&](std::size_t s) {
    return c.circular ? c.min + c.width() * static_cast<double>(s) / static_cast<double>(n)
                      : c.min + c.width() * static_cast<double>(s) / static_cast<double>(n - 1);
  };
  std::vector<double> interest(n, 0.0), danger(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    for (const Behavior& b : behaviors)
      if (const auto w = detail::wish(d, b, axis)) {
        const double angle = distance(c, value(s), *w) / c.width() * 2 * std::numbers::pi;
        interest[s] += std::max(0.0, std::cos(c.circular ? angle : angle / 2));
      }
    Point p = x;
    p[axis] = value(s);
    danger[s] = region->contains(p) ? 0.0 : 1.0;
  }
  const double least = *std::min_element(danger.begin(), danger.end());
  std::size_t best = n;
  for (std::size_t s = 0; s < n; ++s)
    if (danger[s] <= least && (best == n || interest[s] > interest[best])) best = s;
  // A parabola through the best slot and its open neighbours refines the direction.
  auto open = [&](std::size_t s) { return danger[s] <= least; };
  const std::size_t lo = c.circular ? (best + n - 1) % n : (best == 0 ? best : best - 1);
  const std::size_t hi = c.circular ? (best + 1) % n : std::min(best + 1, n - 1);
  double offset = 0;
  if (lo != best && hi != best && open(lo) && open(hi)) {
    const double a = interest[lo], m = interest[best], b = interest[hi];
    const double den = a - 2 * m + b;
    if (den < 0) offset = std::clamp(0.5 * (a - b) / den, -0.5, 0.5);
  }
  const double step =
      c.circular ? c.width() / static_cast<double>(n) : c.width() / static_cast<double>(n - 1);
  const double v = value(best) + offset * step;
  x[axis] = c.circular ? wrap(c, v) : std::clamp(v, c.min, c.max);
  return region->nearest(x);
}

}  // namespace intervote
