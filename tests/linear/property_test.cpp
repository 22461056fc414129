// Polytope regions against sampling: random boxes under random linear (and box) restrictions,
// over 2-3 components, linear and circular. An independent oracle in doubles (each restriction's
// half-spaces evaluated at the point, away from every boundary) must agree with contains(); the
// hull holds every point the region holds; the measure matches a Monte Carlo estimate; the
// pieces partition the region; sample() and nearest() return points the region holds, nearest()
// no farther than any held point.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "intervote/linear/linear_restriction.hpp"
#include "intervote/linear/polytope_region.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "test_gen.hpp"

namespace {

using namespace intervote;
using linear::HalfSpace;
using linear::LinearRestriction;

using intervote::test_support::Gen;

struct Restricted {
  std::vector<HalfSpace> halves;  // empty for a box restriction
  Box box;
  bool keep = false;
};

// Signed margin of x against one half-space (negative inside), and its scale.
double margin(const Domain& d, const HalfSpace& h, const Point& x, double& scale) {
  double s = -h.le;
  scale = std::fabs(h.le);
  for (const auto& [name, a] : h.a) {
    const double t = a * x[d.index(name, "a")];
    s += t;
    scale += std::fabs(t);
  }
  return s;
}

// Whether x is in the restricted set, or nullopt when it lies within rounding of a boundary.
std::optional<bool> oracle(const Domain& d, const Box& start, const std::vector<Restricted>& rs,
                           const Point& x) {
  const double eps = 1e-9;
  auto near_bound = [&](const Box& b) {
    for (std::size_t c = 0; c < d.size(); ++c) {
      const double w = d[c].width();
      if (distance(d[c], x[c], b[c].lo) < eps * w || distance(d[c], x[c], b[c].hi) < eps * w)
        return true;
    }
    return false;
  };
  if (near_bound(start)) return std::nullopt;
  bool in = contains(d, start, x);
  for (const Restricted& r : rs) {
    bool inside_set = true;
    if (r.halves.empty()) {
      if (near_bound(r.box)) return std::nullopt;
      inside_set = contains(d, r.box, x);
    } else {
      for (const HalfSpace& h : r.halves) {
        double scale = 0;
        const double m = margin(d, h, x, scale);
        if (std::fabs(m) < eps * (scale + 1)) return std::nullopt;
        inside_set = inside_set && m < 0;
      }
    }
    in = in && (r.keep ? inside_set : !inside_set);
  }
  return in;
}

HalfSpace random_half(Gen& g, const Domain& d, const Box& near) {
  HalfSpace h;
  const long k = g.integer(1, static_cast<long>(d.size()));
  std::vector<std::size_t> comps(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    comps[i] = i;
  for (std::size_t i = comps.size(); i > 1; --i)
    std::swap(comps[i - 1],
              comps[static_cast<std::size_t>(g.integer(0, static_cast<long>(i) - 1))]);
  Point p(d.size());
  for (std::size_t c = 0; c < d.size(); ++c) {
    const double lo = near[c].lo, hi = near[c].lo <= near[c].hi ? near[c].hi : d[c].max;
    p[c] = g.uni(lo, hi);
  }
  double le = 0;
  for (long i = 0; i < k; ++i) {
    const std::size_t c = comps[static_cast<std::size_t>(i)];
    // Coefficients scaled to the component, small integers or any double.
    double a = g.chance(0.5) ? static_cast<double>(g.integer(-3, 3)) : g.uni(-2, 2);
    if (a == 0) a = 1;
    a /= d[c].width();
    h.a.emplace_back(d[c].name, a);
    le += a * p[c];
  }
  h.le = le;  // through a random point of the box
  return h;
}

TEST(LinearProperty, RegionsAgreeWithSampling) {
  int regions = 0, polytope_kind = 0, multi_piece = 0, compared_points = 0;
  for (std::uint64_t seed = 1; seed <= 250; ++seed) {
    Gen g(seed * 2654435761u);
    std::vector<Component> cs;
    const long n = g.integer(2, 3);
    for (long k = 0; k < n; ++k) {
      const std::string name = "c" + std::to_string(k);
      if (g.chance(0.35))
        cs.push_back({name, 0, 360, true});
      else
        cs.push_back({name, -1, 1 + static_cast<double>(g.integer(0, 3)), false});
    }
    const auto dp = std::make_shared<const Domain>(cs);
    const Domain& d = *dp;
    Box start;
    for (const Component& c : cs) {
      const double a = g.uni(c.min, c.max), b = g.uni(c.min, c.max);
      start.push_back(c.circular ? Interval{a, b} : Interval{std::min(a, b), std::max(a, b)});
    }
    std::vector<Restricted> rs;
    RegionPtr region = std::make_shared<BoxRegion>(dp, start);
    const long nr = g.integer(1, 3);
    for (long r = 0; r < nr; ++r) {
      Restricted x;
      x.keep = g.chance(0.35);
      if (g.chance(0.2)) {
        for (const Component& c : cs) {
          const double a = g.uni(c.min, c.max), w = g.uni(0.1, 0.7) * c.width();
          x.box.push_back(c.circular ? Interval{a, std::fmod(a + w, 360.0)}
                                     : Interval{a, std::min(c.max, a + w)});
        }
        region = std::make_shared<BoxRestriction>(
                     dp, x.box, x.keep ? RestrictionMode::keep : RestrictionMode::forbid)
                     ->apply(region);
      } else {
        const long nh = g.integer(1, 3);
        for (long i = 0; i < nh; ++i)
          x.halves.push_back(random_half(g, d, start));
        region = std::make_shared<LinearRestriction>(
                     dp, x.halves, x.keep ? RestrictionMode::keep : RestrictionMode::forbid)
                     ->apply(region);
      }
      rs.push_back(std::move(x));
    }
    SCOPED_TRACE("seed " + std::to_string(seed));
    ++regions;
    if (region->kind() == "polytope") ++polytope_kind;
    const RegionList pieces = region->pieces();
    if (pieces.size() > 1) ++multi_piece;
    const Box hull = region->empty() ? Box{} : region->hull();
    // Points uniform in the domain: the oracle, the hull, the pieces, Monte Carlo measure.
    Rng rng(seed);
    const BoxRegion all(dp, whole(d));
    const int samples = 1500;
    int held = 0;
    std::vector<Point> held_points;
    for (int k = 0; k < samples; ++k) {
      const Point x = *all.sample(rng);
      const bool in = region->contains(x);
      held += in ? 1 : 0;
      if (in && held_points.size() < 40) held_points.push_back(x);
      const auto expected = oracle(d, start, rs, x);
      if (!expected) continue;
      ++compared_points;
      ASSERT_EQ(in, *expected) << "at " << x[0] << ", " << x[1];
      if (in) {
        ASSERT_TRUE(contains(d, hull, x));
        int holders = 0;
        for (const RegionPtr& p : pieces)
          holders += p->contains(x) ? 1 : 0;
        ASSERT_EQ(holders, 1);
      }
    }
    const double total = volume(d, whole(d));
    const double estimate = total * held / samples;
    const double sd = total * std::sqrt(0.25 / samples);
    EXPECT_NEAR(region->measure(), estimate, 4.5 * sd + 1e-9);
    double piece_sum = 0;
    for (const RegionPtr& p : pieces)
      piece_sum += p->measure();
    EXPECT_NEAR(piece_sum, region->measure(), 1e-9 * total);
    if (region->empty()) continue;
    for (int k = 0; k < 20; ++k) {
      const auto p = region->sample(rng);
      ASSERT_TRUE(p);
      ASSERT_TRUE(region->contains(*p));
    }
    const Point target = *all.sample(rng);
    const auto near = region->nearest(target);
    if (region->measure() > 0) {
      ASSERT_TRUE(near);
    }
    if (near) {
      ASSERT_TRUE(region->contains(*near));
      for (const Point& q : held_points)
        EXPECT_LE(normalized_distance(d, target, *near), normalized_distance(d, target, q) + 1e-12);
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(polytope_kind, 150);
  EXPECT_GT(multi_piece, 20);
  EXPECT_GT(compared_points, 300000);
  std::cout << regions << " regions, " << polytope_kind << " polytope regions, " << multi_piece
            << " in several pieces, " << compared_points << " points compared\n";
}

}  // namespace
