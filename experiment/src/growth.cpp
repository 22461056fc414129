#include "intervote/experiment/growth.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <cmath>
#include <utility>

#include "intervote/error.hpp"
#include "intervote/experiment/seed.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace intervote::experiment {

namespace {

// The m-th (from 0) nested interval on one axis of [0, 1], breadth first, as in a Cantor set
// that removes the middle half: level d (from 1) removes the middle half of each of the 2^(d-1)
// gaps of length 4^-(d-1) the earlier levels left, left to right, so each interval lies strictly
// inside a gap (a quarter of the gap on either side) and m intervals on an axis leave m + 1
// separate parts. Bounds are multiples of 4^-d: exact.
Interval nested(std::size_t m) {
  const std::size_t q = m + 1;
  const int level = static_cast<int>(std::bit_width(q));  // q in [2^(level-1), 2^level)
  const std::size_t gap = q - (std::size_t{1} << (level - 1));
  // The gap's start: each binary digit of `gap`, first digit first, keeps the left or the
  // right quarter of the gap before.
  double start = 0, length = 1;
  for (int digit = level - 2; digit >= 0; --digit) {
    if ((gap >> digit) & 1) start += 0.75 * length;
    length /= 4;
  }
  return {start + length / 4, start + 3 * length / 4};
}

// Shortest text that reads back as the same double.
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string var(std::size_t i) {
  std::string name = "x";
  name += std::to_string(i + 1);
  return name;
}

Box whole_box(std::size_t n) {
  return Box(n, Interval{0.0, 1.0});
}

RestrictionPtr forbid_box(const std::shared_ptr<const Domain>& d, Box b) {
  return std::make_shared<BoxRestriction>(d, std::move(b), BoxRestriction::Mode::forbid);
}

// Adversarial sets (every bound dyadic):
//   interval   the j-th forbids nested(j / n) on component j mod n: slabs round-robin, each
//              strictly inside a gap of its component, so the agenda is a grid of
//              prod_c (k_c + 1) boxes, each its own piece (k_c the slabs on component c);
//   box        the j-th forbids nested(j) on x1 × [1/4, 3/4] on the others: a hole strictly
//              inside one box of the region (every earlier hole is in another x1 slab), which
//              peels it into 2n boxes; the region stays one piece when n >= 2;
//   polygon    the j-th is a band crossing the whole domain within the slab nested(j / 2) on x1
//              (j even) or x2 (j odd), its waist narrowed by oblique edges: the polygon form
//              of the interval slabs over two components, (k_1 + 1)(k_2 + 1) pieces;
//   nonlinear  the interval slabs as predicates, abs(x_c - centre) <= half;
//   linear     the interval slabs tilted: lo + t x_{c+1} <= x_c <= hi - t + t x_{c+1} on
//              c = j mod n, t a quarter of the slab nested(j / n)'s width, so the sheared slab
//              stays within [lo, hi]: the interval shape's grid of pieces, none of them a box.
RestrictionPtr adversarial(const std::shared_ptr<const Domain>& d, GrowthShape shape, std::size_t j,
                           const GrowthSolvers& solvers) {
  const std::size_t n = d->size();
  switch (shape) {
    case GrowthShape::interval: {
      Box b = whole_box(n);
      b[j % n] = nested(j / n);
      return forbid_box(d, std::move(b));
    }
    case GrowthShape::box: {
      Box b(n, Interval{0.25, 0.75});
      b[0] = nested(j);
      return forbid_box(d, std::move(b));
    }
    case GrowthShape::polygon: {
      const Interval v = nested(j / 2);
      const double waist = (v.hi - v.lo) / 4;
      // A band within the slab v, from below the domain (-1/4) to above it (5/4), narrowed to
      // half its width at 1/2 by oblique edges: within the slab (so the bands are as disjoint as
      // the intervals) and no union of boxes.
      GrowthRing ring{{v.lo, -0.25}, {v.hi, -0.25}, {v.hi - waist, 0.5},
                      {v.hi, 1.25},  {v.lo, 1.25},  {v.lo + waist, 0.5}};
      if (j % 2 == 1) {  // the same band across x1: swap the axes, and reverse to keep the
                         // ring counter-clockwise
        for (auto& p : ring)
          std::swap(p[0], p[1]);
        std::reverse(ring.begin() + 1, ring.end());
      }
      return solvers.polygon(d, ring);
    }
    case GrowthShape::nonlinear: {
      const Interval v = nested(j / n);
      const double centre = (v.lo + v.hi) / 2, half = (v.hi - v.lo) / 2;
      std::string text = "abs(";  // appended piecewise: GCC 12 gives a false -Wrestrict
      text += var(j % n);
      text += " - ";
      text += number(centre);
      text += ") <= ";
      text += number(half);
      return solvers.nonlinear(d, text);
    }
    case GrowthShape::linear: {
      const Interval v = nested(j / n);
      const std::size_t c = j % n, next = (c + 1) % n;
      const double t = (v.hi - v.lo) / 4;  // dyadic: every coefficient exact
      std::vector<double> up(n, 0.0), down(n, 0.0);
      up[c] = 1;  // x_c - t x_next <= hi - t
      up[next] = -t;
      down[c] = -1;  // -x_c + t x_next <= -lo
      down[next] = t;
      return solvers.linear(d, {{up, v.hi - t}, {down, -v.lo}});
    }
  }
  return nullptr;
}

// Random sets:
//   interval   a component drawn uniformly, centre in [0, 1], half-width in [0.01, 0.08];
//   box        centre in [0, 1]^n, half-widths in [0.02, 0.2];
//   polygon    a triangle: three vertices uniform in a square of half-side r in [0.05, 0.25]
//              around a centre in [0, 1]^2, redrawn while its area is under r^2 / 4;
//   nonlinear  a ball: sum_c (x_c - centre_c)^2 <= r^2, centre in [0, 1]^n, r in [0.05, 0.25];
//   linear     a simplex around a centre in [0, 1]^n: n + 1 half-spaces a_k (x - centre) <= r,
//              r in [0.05, 0.25], normals the corners of a regular-ish simplex turned at random.
RestrictionPtr random_set(const std::shared_ptr<const Domain>& d, GrowthShape shape, Rng& rng,
                          const GrowthSolvers& solvers) {
  const std::size_t n = d->size();
  switch (shape) {
    case GrowthShape::interval: {
      Box b = whole_box(n);
      const std::size_t c = rng.index(n);
      const double centre = rng.uniform(), half = rng.uniform(0.01, 0.08);
      b[c] = {centre - half, centre + half};
      return forbid_box(d, std::move(b));
    }
    case GrowthShape::box: {
      Box b(n);
      for (std::size_t c = 0; c < n; ++c) {
        const double centre = rng.uniform(), half = rng.uniform(0.02, 0.2);
        b[c] = {centre - half, centre + half};
      }
      return forbid_box(d, std::move(b));
    }
    case GrowthShape::polygon: {
      const double cx = rng.uniform(), cy = rng.uniform(), r = rng.uniform(0.05, 0.25);
      for (;;) {
        GrowthRing ring(3);
        for (auto& p : ring)
          p = {cx + rng.uniform(-r, r), cy + rng.uniform(-r, r)};
        const double twice_area = (ring[1][0] - ring[0][0]) * (ring[2][1] - ring[0][1]) -
                                  (ring[2][0] - ring[0][0]) * (ring[1][1] - ring[0][1]);
        if (std::abs(twice_area) < r * r / 2) continue;  // a sliver: draw again
        if (twice_area < 0) std::swap(ring[1], ring[2]);
        return solvers.polygon(d, ring);
      }
    }
    case GrowthShape::nonlinear: {
      std::string sum;
      for (std::size_t c = 0; c < n; ++c) {
        if (c > 0) sum += " + ";
        sum += '(';
        sum += var(c);
        sum += " - ";
        sum += number(rng.uniform());
        sum += ")^2";
      }
      const double r = rng.uniform(0.05, 0.25);
      return solvers.nonlinear(d, sum + " <= " + number(r * r));
    }
    case GrowthShape::linear: {
      std::vector<double> centre(n);
      for (double& x : centre)
        x = rng.uniform();
      const double r = rng.uniform(0.05, 0.25);
      // Normals e_c (c < n) and -(1, ..., 1), each perturbed: they span positively, so the
      // polytope is bounded.
      std::vector<GrowthHalfSpace> halves;
      for (std::size_t k = 0; k <= n; ++k) {
        GrowthHalfSpace h;
        h.a.assign(n, 0.0);
        for (std::size_t c = 0; c < n; ++c)
          h.a[c] = (k == n ? -1.0 : (k == c ? 1.0 : 0.0)) + rng.uniform(-0.2, 0.2);
        h.le = r;
        for (std::size_t c = 0; c < n; ++c)
          h.le += h.a[c] * centre[c];
        halves.push_back(std::move(h));
      }
      return solvers.linear(d, halves);
    }
  }
  return nullptr;
}

// Why a shape cannot run here, or empty.
std::string unavailable(GrowthShape shape, std::size_t components, const GrowthSolvers& s) {
  if (shape == GrowthShape::polygon && !s.polygon) return "needs intervote::cgal (polygons)";
  if (shape == GrowthShape::nonlinear && !s.nonlinear)
    return "needs intervote::nlopt (nonlinear predicates)";
  if (shape == GrowthShape::polygon && components < 2) return "a polygon needs two components";
  if (shape == GrowthShape::linear && !s.linear) return "needs intervote::linear";
  if (shape == GrowthShape::linear && components < 2)
    return "a coupled half-space needs two components";
  return {};
}

template <class T>
void require_list(const std::vector<T>& v, const char* field) {
  if (v.empty()) throw InputError(field, "needs at least one value");
}

}  // namespace

std::shared_ptr<const Domain> growth_domain(std::size_t components) {
  std::vector<Component> cs;
  for (std::size_t i = 0; i < components; ++i)
    cs.push_back({var(i), 0.0, 1.0, false});
  return std::make_shared<const Domain>(std::move(cs));
}

std::vector<RestrictionPtr> growth_restrictions(const std::shared_ptr<const Domain>& domain,
                                                GrowthShape shape, GrowthPlacement placement,
                                                std::size_t repeat, std::size_t count,
                                                const GrowthOptions& options) {
  const std::string why = unavailable(shape, domain->size(), options.solvers);
  if (!why.empty()) throw InputError("shapes", std::string(to_string(shape)) + " " + why);
  const std::string series =
      "growth/" + std::string(to_string(shape)) + "/" + std::string(to_string(placement));
  Rng rng(run_seed(options.seed, series, static_cast<double>(domain->size()), repeat));
  std::vector<RestrictionPtr> out;
  out.reserve(count);
  for (std::size_t j = 0; j < count; ++j)
    out.push_back(placement == GrowthPlacement::adversarial
                      ? adversarial(domain, shape, j, options.solvers)
                      : random_set(domain, shape, rng, options.solvers));
  return out;
}

GrowthRow run_growth_case(const GrowthCase& c, const std::vector<RestrictionPtr>& series,
                          const GrowthOptions& options) {
  if (series.size() < c.restrictions)
    throw Error("run_growth_case: the series holds fewer sets than the case needs");
  const auto domain = growth_domain(c.components);
  Options o;
  o.split = c.policy;
  o.agenda_cap = options.agenda_cap;
  o.vote.tiebreak = TieBreak::first;
  const ActionSelector selector(domain, o);
  // The proposer wants the whole domain (not indifferent: it ranks pieces by their hulls).
  std::vector<std::pair<std::string, Interval>> bounds;
  for (const Component& k : domain->components())
    bounds.push_back({k.name, {k.min, k.max}});
  std::vector<Behavior> behaviors{
      {"Proposer",
       {Alternative::from_bounds(*domain, bounds)},
       {series.begin(), series.begin() + static_cast<std::ptrdiff_t>(c.restrictions)}}};

  GrowthRow row;
  row.c = c;
  if (options.heap.mark) options.heap.mark();
  const auto start = std::chrono::steady_clock::now();
  try {
    const Decision d = selector.decide(behaviors, std::nullopt, options.seed);
    row.entries = d.agenda.size();
    for (const AgendaItem& item : d.agenda)
      row.cells += item.region->size();
    row.undecided = d.undecided;
  } catch (const LimitError& e) {
    row.status = GrowthStatus::cap;
    row.note = e.what();
  }
  row.micros =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  if (options.heap.peak) row.peak_bytes = options.heap.peak();
  return row;
}

std::vector<GrowthRow> run_growth(const GrowthOptions& options,
                                  const std::function<void(const GrowthRow&)>& done) {
  require_list(options.restrictions, "restrictions");
  require_list(options.components, "components");
  require_list(options.shapes, "shapes");
  require_list(options.policies, "policies");
  require_list(options.placements, "placements");
  require_list(options.solver_restrictions, "restrictions");
  for (const auto* list : {&options.restrictions, &options.solver_restrictions})
    for (std::size_t k : *list)
      if (k < 1 || k > 4096) throw InputError("restrictions", "each must be in [1, 4096]");
  for (std::size_t n : options.components)
    if (n < 1 || n > 16) throw InputError("components", "each must be in [1, 16]");
  if (options.repeats < 1 || options.repeats > 1000)
    throw InputError("repeats", "must be in [1, 1000]");
  if (options.agenda_cap < 1) throw InputError("agenda-cap", "must be at least 1");

  std::vector<GrowthRow> rows;
  auto emit = [&](GrowthRow row) {
    if (done) done(row);
    rows.push_back(std::move(row));
  };
  for (GrowthShape shape : options.shapes)
    for (GrowthPlacement placement : options.placements)
      for (std::size_t n : options.components)
        for (std::size_t repeat = 0; repeat < options.repeats; ++repeat) {
          const bool solver = shape == GrowthShape::polygon || shape == GrowthShape::nonlinear ||
                              shape == GrowthShape::linear;
          const auto& counts = solver ? options.solver_restrictions : options.restrictions;
          const std::string why = unavailable(shape, n, options.solvers);
          std::vector<RestrictionPtr> series;
          if (why.empty())
            series = growth_restrictions(growth_domain(n), shape, placement, repeat,
                                         *std::max_element(counts.begin(), counts.end()), options);
          for (SplitPolicy policy : options.policies)
            for (std::size_t k : counts) {
              const GrowthCase c{shape, placement, n, policy, k, repeat};
              if (!why.empty()) {
                GrowthRow row;
                row.c = c;
                row.status = GrowthStatus::skipped;
                row.note = why;
                emit(std::move(row));
                continue;
              }
              emit(run_growth_case(c, series, options));
            }
        }
  return rows;
}

}  // namespace intervote::experiment
