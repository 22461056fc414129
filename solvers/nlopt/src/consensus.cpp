#include "intervote/nlopt/consensus.hpp"

#include <algorithm>
#include <exception>
#include <limits>

#include <nlopt.hpp>

#include "intervote/region/median.hpp"
#include "search_space.hpp"

namespace intervote::nlopt {

double disagreement(const Domain& d, std::span<const std::vector<Alternative>> proposals,
                    const Point& x) {
  double sum = 0;
  for (const std::vector<Alternative>& own : proposals) {
    double best = std::numeric_limits<double>::infinity();
    for (const Alternative& a : own)
      best = std::min(best, normalized_distance(d, x, nearest(d, a.box, x)));
    if (!own.empty()) sum += best;
  }
  return sum;
}

namespace {

struct Search {
  const detail::SearchSpace& space;
  std::span<const std::vector<Alternative>> proposals;
  Point x;
  double evaluate(std::span<const double> u) {
    space.point(u, x);
    return disagreement(space.domain(), proposals, x);
  }
};

double objective(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free
  return static_cast<Search*>(data)->evaluate(std::span<const double>(u, n));
}

// The minimiser of disagreement over box b from the point `start` of b (subplex; NLopt's
// exceptions end the search with the best point so far, or `start`).
Point minimise(const Domain& d, const Box& b, std::span<const std::vector<Alternative>> proposals,
               const Point& start, int evaluations) {
  const detail::SearchSpace space(d, b);
  const std::size_t n = space.dimension();
  if (n == 0) return start;
  std::vector<double> u(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = space.free_components()[k];
    u[k] = std::clamp(space.offset(i, start[i]) / width(d[i], b[i]), 0.0, 1.0);
  }
  Search s{space, proposals, Point(d.size())};
  double best = 0;
  try {
    ::nlopt::opt opt(::nlopt::LN_SBPLX, static_cast<unsigned>(n));
    opt.set_lower_bounds(0.0);
    opt.set_upper_bounds(1.0);
    opt.set_min_objective(objective, &s);
    opt.set_maxeval(std::max(evaluations, 1));
    opt.set_xtol_abs(1e-10);
    opt.set_initial_step(0.25);
    opt.optimize(u, best);
  } catch (const std::exception&) {
    // roundoff_limited and friends: u holds the best point NLopt reached.
  }
  Point x(d.size());
  space.point(u, x);
  return x;
}

}  // namespace

std::optional<Point> ConsensusSelector::select(const SelectionContext& ctx, Rng& rng) const {
  (void)rng;
  const Region& region = ctx.region;
  if (region.empty()) return std::nullopt;
  const Domain& d = region.domain();
  const std::span<const std::vector<Alternative>> proposals(ctx.proposals);
  const Point centre = midpoint(d, ctx.hull);
  const Point free = minimise(d, ctx.hull, proposals, centre, options_.evaluations);
  if (region.contains(free)) return free;

  std::optional<Point> best;
  double best_f = 0;
  auto consider = [&](const Point& p) {
    if (!region.contains(p)) return;
    const double f = disagreement(d, proposals, p);
    if (!best || f < best_f) {
      best = p;
      best_f = f;
    }
  };
  if (const auto p = region.nearest(free)) consider(*p);
  // The cells whose nearest point to the free minimiser scores best, searched in turn.
  const RegionList cells = region.cells();
  std::vector<std::pair<double, std::size_t>> ranked;
  ranked.reserve(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    ranked.emplace_back(disagreement(d, proposals, nearest(d, cells[k]->hull(), free)), k);
  const std::size_t searched = std::min(options_.cells, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(searched),
                    ranked.end());
  for (std::size_t r = 0; r < searched; ++r) {
    const Box b = cells[ranked[r].second]->hull();
    const Point p = minimise(d, b, proposals, nearest(d, b, free), options_.evaluations);
    if (region.contains(p)) {
      consider(p);
    } else if (const auto q = region.nearest(p)) {
      consider(*q);
    }
  }
  if (!best) return median_point(region, ctx.hull);
  return best;
}

}  // namespace intervote::nlopt
