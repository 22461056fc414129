#include <algorithm>
#include <cmath>

#include "intervote/arbiter/arbiters.hpp"
#include "intervote/restriction/feasible.hpp"

namespace intervote {

std::optional<Point> DamnArbiter::decide(const std::shared_ptr<const Domain>& domain,
                                         const std::vector<Behavior>& behaviors,
                                         const std::optional<Point>& current) const {
  const Domain& d = *domain;
  const RegionPtr region = feasible_region(domain, behaviors);
  if (region->empty() || slots_ < 2) return std::nullopt;
  const Point fused = detail::fused_wish(d, behaviors, current);
  Point x = fused;
  const std::size_t n = slots_;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    // Arc s: its centre (a circle is cut into n arcs; a line into n arcs from min to max).
    const double step = c.width() / static_cast<double>(n);
    auto centre = [&](std::size_t s) { return c.min + step * (static_cast<double>(s) + 0.5); };
    std::vector<double> votes(n, 0.0);
    bool any = false;
    for (std::size_t s = 0; s < n; ++s) {
      for (const Behavior& b : behaviors)
        if (const auto w = detail::wish(d, b, i)) {
          any = true;
          const double arcs = distance(c, centre(s), *w) / step;
          votes[s] += std::max(0.0, 1.0 - arcs / spread_);
        }
      Point p = fused;
      p[i] = centre(s);
      if (!region->contains(p)) votes[s] -= 1.0;
    }
    if (!any) continue;  // nobody votes on this component: the fused value stays
    const std::size_t best =
        static_cast<std::size_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    x[i] = centre(best);
  }
  return region->nearest(x);
}

}  // namespace intervote
