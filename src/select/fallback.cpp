#include "intervote/select/fallback.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "intervote/region/median.hpp"
#include "intervote/restriction/distances.hpp"
#include "intervote/restriction/feasible.hpp"

namespace intervote {

namespace {

struct Soft {
  const Restriction* restriction;
  double weight;
};

}  // namespace

std::optional<Point> fallback_point(const std::shared_ptr<const Domain>& domain,
                                    const std::vector<Behavior>& behaviors,
                                    const std::optional<Point>& current) {
  const Domain& d = *domain;
  const RegionPtr region = feasible_region(domain, behaviors, true);
  if (region->empty()) return std::nullopt;
  std::vector<Soft> soft;
  for (const Behavior& b : behaviors)
    for (std::size_t k = 0; k < b.restrictions.size() && k < b.soft.size(); ++k)
      if (b.soft[k] > 0) soft.push_back({b.restrictions[k].get(), b.soft[k]});

  auto cost = [&](const Point& x) {
    double c = 0;
    for (const Soft& s : soft)
      c = std::max(c, s.weight * violation(*s.restriction, d, x));
    return c;
  };
  auto away = [&](const Point& x) { return current ? normalized_distance(d, x, *current) : 0.0; };
  std::optional<Point> best;
  double best_cost = 0, best_away = 0;
  auto consider = [&](const Point& x) {
    if (!region->contains(x)) return false;
    const double c = cost(x), a = away(x);
    if (best && !(c < best_cost || (c == best_cost && a < best_away))) return false;
    best = x;
    best_cost = c;
    best_away = a;
    return true;
  };

  const RegionList cells = region->cells();
  const double per_cell = 20000.0 / static_cast<double>(std::max<std::size_t>(cells.size(), 1));
  const int grid = std::clamp(
      static_cast<int>(std::floor(std::pow(per_cell, 1.0 / static_cast<double>(d.size())))), 2, 9);
  if (current) consider(*current);
  for (const RegionPtr& cell : cells) {
    const Box h = cell->hull();
    consider(midpoint(d, h));
    for_each_grid_point(d, h, grid, [&](const Point& p) { consider(p); });
  }
  if (!best) return median_point(*region);
  // Compass search from the best grid point: steps from 1/16 of each width down to 2^-40.
  for (double step = 1.0 / 16; step > 0x1.0p-40; step /= 2) {
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t i = 0; i < d.size(); ++i)
        for (const double sign : {-1.0, 1.0}) {
          Point q = *best;
          const double v = q[i] + sign * step * d[i].width();
          q[i] = d[i].circular ? wrap(d[i], v) : std::clamp(v, d[i].min, d[i].max);
          const double before = best_cost;
          if (consider(q) && best_cost < before) improved = true;
        }
    }
  }
  return best;
}

}  // namespace intervote
