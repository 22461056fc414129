#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::optional<Point> ProposerSelector::select(const SelectionContext& ctx, Rng& rng) const {
  const std::vector<Alternative>& own = ctx.proposals[ctx.proposer];
  if (own.empty()) return MedianSelector{}.select(ctx, rng);
  const Domain& d = ctx.region.domain();
  const Point fallback = ctx.current ? *ctx.current : midpoint(d, ctx.hull);
  // With several proposals, the one nearest the winning hull is the one it came from.
  const Alternative* best = &own.front();
  double best_d = 0;
  bool first = true;
  for (const Alternative& a : own) {
    const double m = preference_measure(d, ctx.preference, {a}, ctx.hull);
    if (first || m < best_d) {
      best = &a;
      best_d = m;
      first = false;
    }
  }
  Point wish(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    wish[i] = best->indifferent[i] ? fallback[i] : midpoint(d[i], best->box[i]);
  return ctx.region.nearest(wish);
}

}  // namespace intervote
