#include "intervote/nlopt/hull.hpp"

#include <algorithm>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

#include "search_space.hpp"

namespace intervote::nlopt {

namespace {

using detail::SearchSpace;

// The admitted points seen so far, as extreme offsets per free coordinate.
struct Extent {
  struct End {
    double offset;
    double value;
  };
  std::vector<End> lo, hi;

  Extent(const SearchSpace& s, const Point& x) {
    for (std::size_t i : s.free_components()) {
      const End e{s.offset(i, x[i]), x[i]};
      lo.push_back(e);
      hi.push_back(e);
    }
  }
  void add(const SearchSpace& s, const Point& x) {
    for (std::size_t k = 0; k < lo.size(); ++k) {
      const std::size_t i = s.free_components()[k];
      const End e{s.offset(i, x[i]), x[i]};
      if (e.offset < lo[k].offset) lo[k] = e;
      if (e.offset > hi[k].offset) hi[k] = e;
    }
  }
};

// Writes the arc [lo, hi] with hi at the seam as max rather than min.
Interval stored(const Component& c, double lo, double hi, bool positive) {
  if (c.circular && positive && hi == c.min) hi = c.max;
  return {lo, hi};
}

struct FaceSearch {
  const SearchSpace& space;
  std::span<const RestrictionPtr> restrictions;
  Extent& extent;
  std::size_t k;  // the coordinate pushed
  double sign;    // +1 minimises it, -1 maximises it
  Point x;
};

double face_objective(unsigned n, const double* u, double* grad, void* data) {
  (void)n;
  (void)grad;
  const auto* s = static_cast<const FaceSearch*>(data);
  return s->sign * u[s->k];
}

void face_constraints(unsigned m, double* result, unsigned n, const double* u, double* grad,
                      void* data) {
  (void)grad;
  auto* s = static_cast<FaceSearch*>(data);
  s->space.point(std::span<const double>(u, n), s->x);
  bool feasible = true;
  for (unsigned j = 0; j < m; ++j) {
    result[j] = detail::violation(s->space.domain(), *s->restrictions[j], s->x);
    feasible = feasible && result[j] <= 0;
  }
  if (feasible && std::all_of(s->restrictions.begin(), s->restrictions.end(),
                              [&](const RestrictionPtr& r) { return r->admits(s->x); }))
    s->extent.add(s->space, s->x);
}

// Pushes one face of the inner hull outward with COBYLA from the witness u0.
void push_face(FaceSearch& s, std::vector<double> u0, int evaluations) {
  try {
    ::nlopt::opt opt(::nlopt::LN_COBYLA, static_cast<unsigned>(u0.size()));
    opt.set_lower_bounds(0.0);
    opt.set_upper_bounds(1.0);
    opt.set_min_objective(face_objective, &s);
    const std::vector<double> tol(s.restrictions.size(), 0.0);
    opt.add_inequality_mconstraint(face_constraints, &s, tol);
    opt.set_maxeval(std::max(evaluations, 1));
    opt.set_xtol_abs(1e-12);
    opt.set_initial_step(0.25);
    double f = 0;
    opt.optimize(u0, f);
  } catch (const ::nlopt::forced_stop&) {
  } catch (const ::nlopt::roundoff_limited&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::bad_alloc&) {
  } catch (const std::runtime_error&) {
  }
}

// Best-first search of `slab` for the first cell along component i (from the lower end, or from
// the upper end when `upper`) that is not proved outside. Returns that cell's bound, or
// `fallback` when every cell is proved outside.
double outer_bound(const SearchSpace& s, std::span<const RestrictionPtr> rs, const Box& slab,
                   std::size_t i, bool upper, double fallback, const HullOptions& o) {
  const Domain& d = s.domain();
  auto key = [&](const Box& c) { return upper ? -s.offset(i, c[i].hi) : s.offset(i, c[i].lo); };
  std::vector<std::pair<double, Box>> heap;  // min-heap on key
  auto cmp = [](const auto& a, const auto& b) { return a.first > b.first; };
  heap.emplace_back(key(slab), slab);
  int budget = std::max(o.classifications_per_face, 1);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), cmp);
    Box cell = std::move(heap.back().second);
    heap.pop_back();
    const Verdict v = detail::judge(rs, cell);
    --budget;
    if (v == Verdict::outside) continue;
    // The widest coordinate of the cell relative to the hull, the face's own counted double:
    // cutting across the face is what moves it.
    std::size_t widest = d.size();
    double best = 0, widest_rel = 0;
    for (std::size_t j : s.free_components()) {
      const double rel = width(d[j], cell[j]) / width(d[j], s.box()[j]);
      const double score = j == i ? 2 * rel : rel;
      if (score > best) {
        best = score;
        widest = j;
        widest_rel = rel;
      }
    }
    if (v == Verdict::inside || budget <= 0 || widest == d.size() || widest_rel <= o.tolerance)
      return upper ? cell[i].hi : cell[i].lo;
    auto [a, b] = detail::split(d, cell, widest);
    heap.emplace_back(key(a), std::move(a));
    std::push_heap(heap.begin(), heap.end(), cmp);
    heap.emplace_back(key(b), std::move(b));
    std::push_heap(heap.begin(), heap.end(), cmp);
  }
  return fallback;
}

bool prove_empty(const SearchSpace& s, std::span<const RestrictionPtr> rs, const HullOptions& o) {
  std::vector<Box> todo{s.box()};
  int budget = std::max(o.classifications_per_face, 1) * 2;
  while (!todo.empty()) {
    if (budget-- <= 0) return false;
    Box cell = std::move(todo.back());
    todo.pop_back();
    const Verdict v = detail::judge(rs, cell);
    if (v == Verdict::outside) continue;
    if (v == Verdict::inside || s.dimension() == 0) return false;
    std::size_t widest = s.free_components().front();
    double best = -1;
    for (std::size_t j : s.free_components()) {
      const double rel = width(s.domain()[j], cell[j]) / width(s.domain()[j], s.box()[j]);
      if (rel > best) {
        best = rel;
        widest = j;
      }
    }
    if (best <= o.tolerance) return false;
    auto [a, b] = detail::split(s.domain(), cell, widest);
    todo.push_back(std::move(a));
    todo.push_back(std::move(b));
  }
  return true;
}

}  // namespace

TightHull tighten_hull(const Domain& d, const Box& hull,
                       std::span<const RestrictionPtr> restrictions, Rng& rng,
                       const HullOptions& options) {
  TightHull out{hull, std::nullopt, false};
  if (hull.size() != d.size() || !valid_box(d, hull, /*within_domain=*/false)) return out;
  const SearchSpace space(d, hull);
  const std::optional<Point> w = find_witness(d, hull, restrictions, rng, options.witness);
  if (!w) {
    out.proved_empty = prove_empty(space, restrictions, options);
    return out;
  }
  Extent extent(space, *w);
  const std::size_t n = space.dimension();
  std::vector<double> u0(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = space.free_components()[k];
    u0[k] = space.offset(i, (*w)[i]) / width(d[i], hull[i]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (double sign : {1.0, -1.0}) {
      FaceSearch s{space, restrictions, extent, k, sign, {}};
      push_face(s, u0, options.evaluations_per_face);
    }
  }
  Box inner = hull;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = space.free_components()[k];
    inner[i] = stored(d[i], extent.lo[k].value, extent.hi[k].value,
                      extent.hi[k].offset > extent.lo[k].offset);
  }
  out.inner = inner;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = space.free_components()[k];
    const Component& c = d[i];
    if (c.circular && hull[i] == whole(c)) continue;  // no faces to move
    if (extent.lo[k].offset > 0) {
      Box slab = hull;
      slab[i] = stored(c, hull[i].lo, inner[i].lo, true);
      out.outer[i].lo =
          outer_bound(space, restrictions, slab, i, /*upper=*/false, inner[i].lo, options);
    }
    if (extent.hi[k].offset < width(c, hull[i])) {
      Box slab = hull;
      slab[i] = {inner[i].hi == c.max && c.circular ? c.min : inner[i].hi, hull[i].hi};
      out.outer[i].hi =
          outer_bound(space, restrictions, slab, i, /*upper=*/true, inner[i].hi, options);
    }
  }
  return out;
}

}  // namespace intervote::nlopt
