// Polygon Booleans against sampled point membership (random polygons, holes, boxes and seams,
// fixed seeds): every sampled point of a result satisfies every restriction, points of the
// proposal that clearly satisfy all of them are in it, points that clearly violate one are
// not, and the measure agrees with a Monte Carlo count. The oracle is independent of CGAL
// (winding numbers in doubles, with a margin around the boundaries).

#include <gtest/gtest.h>

#include <cmath>

#include "cgal_support.hpp"
#include "intervote/random.hpp"

namespace {

using namespace ivcgal;
using intervote::RestrictionPtr;
using PMode = PolygonRestriction::Mode;

struct Scenario {
  std::shared_ptr<const Domain> domain;
  Box proposal;
  std::vector<RestrictionPtr> restrictions;
  // Oracle of each restriction: a polygon, or a box.
  std::vector<Oracle> polygons;
  std::vector<std::pair<Box, bool>> boxes;  // box, keep
  std::vector<bool> is_polygon;
  std::string text;
};

Scenario random_scenario(Gen& g) {
  Scenario s;
  std::vector<Component> cs;
  const long n = g.chance(0.8) ? 2 : 3;
  for (long k = 0; k < n; ++k) {
    std::string name = "c";
    name += static_cast<char>('0' + k);
    if (g.chance(0.4)) {
      cs.push_back(g.chance(0.5) ? Component{name, 0, 360, true}
                                 : Component{name, -180, 180, true});
    } else {
      const double lo = g.uni(-5, 5);
      cs.push_back({name, lo, lo + g.uni(1, 10), false});
    }
  }
  s.domain = std::make_shared<const Domain>(std::move(cs));
  const Domain& d = *s.domain;
  std::size_t i = 0, j = 1;
  if (n == 3 && g.chance(0.5)) j = 2;
  if (g.chance(0.5)) std::swap(i, j);  // "over" in either order
  for (const Component& c : d.components()) {
    const double w = c.width();
    if (g.chance(0.15)) {
      s.proposal.push_back({c.min, c.max});
    } else if (!c.circular) {
      const double a = g.uni(c.min, c.max), b = g.uni(c.min, c.max);
      s.proposal.push_back({std::min(a, b), std::max(a, b)});
    } else {
      const double lo = g.uni(c.min, c.max), len = g.uni(0.1, 0.9) * w;
      double hi = lo + len;
      if (hi >= c.max) hi -= w;
      s.proposal.push_back({lo, hi});
    }
  }
  std::ostringstream text;
  text.precision(17);
  text << "proposal " << describe(s.proposal);
  const long nr = g.integer(1, 3);
  for (long r = 0; r < nr; ++r) {
    const bool keep = g.chance(0.4);
    if (g.chance(0.75)) {
      // A star around a point of (or near) the proposal; on a circle possibly past the seam.
      const Component &ci = d[i], &cj = d[j];
      auto centre = [&](const Component& c, const Interval& v) {
        const double x = v.lo + g.uni(-0.2, 1.2) * extent(c, v);
        return c.circular && g.chance(0.3) ? x + (g.chance(0.5) ? c.width() : -c.width()) : x;
      };
      const double cx = centre(ci, s.proposal[i]), cy = centre(cj, s.proposal[j]);
      const double sx = ci.width() * g.uni(0.05, 0.5), sy = cj.width() * g.uni(0.05, 0.5);
      Oracle o;
      o.i = i;
      o.j = j;
      o.keep = keep;
      o.outer = star(g, cx, cy, sx, sy, 0.4, 1.0, static_cast<int>(g.integer(3, 9)));
      if (g.chance(0.3)) o.holes.push_back(star(g, cx, cy, sx, sy, 0.05, 0.3, 5));
      if (o.outer.size() < 3) continue;
      s.restrictions.push_back(std::make_shared<PolygonRestriction>(
          s.domain, std::array<std::string, 2>{ci.name, cj.name}, o.outer, o.holes,
          keep ? PMode::keep : PMode::forbid));
      s.polygons.push_back(o);
      s.boxes.push_back({});
      s.is_polygon.push_back(true);
      text << "\n" << (keep ? "keep " : "forbid ") << describe(o.outer);
      for (const Ring& h : o.holes)
        text << " hole " << describe(h);
    } else {
      std::vector<std::pair<std::string, Interval>> bounds;
      for (const Component& c : d.components()) {
        if (!g.chance(0.6)) continue;
        const double a = g.uni(c.min - c.width() / 4, c.max);
        bounds.push_back({c.name, {a, a + c.width() * g.uni(keep ? 0.4 : 0.05, keep ? 1.0 : 0.5)}});
      }
      if (bounds.empty()) continue;
      auto b = BoxRestriction::from_bounds(
          s.domain, bounds, keep ? BoxRestriction::Mode::keep : BoxRestriction::Mode::forbid);
      s.restrictions.push_back(b);
      s.polygons.push_back({});
      s.boxes.push_back({b->box(), keep});
      s.is_polygon.push_back(false);
      text << "\n" << (keep ? "keep box " : "forbid box ") << describe(b->box());
    }
  }
  s.text = text.str();
  return s;
}

// +1: every restriction clearly admits x; -1: one clearly does not; 0: near a boundary.
int oracle(const Scenario& s, const Point& x, double margin) {
  int worst = 1;
  for (std::size_t r = 0; r < s.restrictions.size(); ++r) {
    const int a = s.is_polygon[r]
                      ? admits(*s.domain, s.polygons[r], x, margin)
                      : admits(*s.domain, s.boxes[r].first, s.boxes[r].second, x, margin);
    worst = std::min(worst, a);
  }
  return worst;
}

Point uniform_in(Gen& g, const Domain& d, const Box& b) {
  Point p;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double x = b[k].lo + g.u() * extent(d[k], b[k]);
    p.push_back(d[k].circular ? on_circle(d[k], x) : std::min(x, b[k].hi));
  }
  return p;
}

bool in_box(const Domain& d, const Box& b, const Point& x) {
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Component& c = d[k];
    if (!c.circular) {
      if (x[k] < b[k].lo || x[k] > b[k].hi) return false;
      continue;
    }
    if (extent(c, b[k]) >= c.width()) continue;
    double t = std::fmod(x[k] - b[k].lo, c.width());
    if (t < 0) t += c.width();
    if (t > extent(c, b[k]) && t < c.width()) return false;
  }
  return true;
}

RegionPtr apply_all(const Scenario& s) {
  RegionPtr r = std::make_shared<BoxRegion>(s.domain, s.proposal);
  for (const RestrictionPtr& x : s.restrictions)
    r = x->apply(r);
  return r;
}

TEST(PolygonBooleans, AgainstSampledMembership) {
  int nonempty = 0, split = 0, checked_in = 0, checked_out = 0;
  for (std::uint64_t seed = 1; seed <= 600; ++seed) {
    Gen g(seed * 2654435761u);
    const Scenario s = random_scenario(g);
    if (s.restrictions.empty()) continue;
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.text);
    const Domain& d = *s.domain;
    const RegionPtr r = apply_all(s);
    // Points of the proposal.
    const int n = 1500;
    int clearly_in = 0, unsure = 0;
    for (int k = 0; k < n; ++k) {
      const Point x = uniform_in(g, d, s.proposal);
      const int o = oracle(s, x, 1e-7);
      if (o > 0) {
        ++clearly_in;
        ++checked_in;
        ASSERT_TRUE(r->contains(x)) << describe(x);
      } else if (o < 0) {
        ++checked_out;
        ASSERT_FALSE(r->contains(x)) << describe(x);
      } else {
        ++unsure;
      }
    }
    // The measure against the count (4 standard deviations, plus the points near boundaries).
    const double vol = intervote::volume(d, s.proposal);
    const double f = r->measure() / vol, sd = std::sqrt(0.25 / n);
    EXPECT_GE(f, static_cast<double>(clearly_in) / n - 4 * sd);
    EXPECT_LE(f, static_cast<double>(clearly_in + unsure) / n + 4 * sd);
    if (r->empty()) continue;
    ++nonempty;
    // Points drawn from the result.
    intervote::Rng rng(seed);
    const Box hull = r->hull();
    const intervote::RegionList pieces = r->pieces();
    if (pieces.size() > 1) ++split;
    double piece_measure = 0;
    for (const RegionPtr& p : pieces)
      piece_measure += p->measure();
    EXPECT_NEAR(piece_measure, r->measure(), 1e-9 * std::max(1.0, r->measure()));
    for (int k = 0; k < 60; ++k) {
      const auto x = r->sample(rng);
      ASSERT_TRUE(x);
      ASSERT_TRUE(r->contains(*x)) << describe(*x);
      EXPECT_TRUE(in_box(d, s.proposal, *x)) << describe(*x);
      EXPECT_TRUE(in_box(d, hull, *x)) << describe(*x) << " hull " << describe(hull);
      EXPECT_GE(oracle(s, *x, 1e-9), 0) << describe(*x);
      for (const RestrictionPtr& q : s.restrictions)
        EXPECT_TRUE(q->admits(*x)) << describe(*x);
      int in_pieces = 0;
      for (const RegionPtr& p : pieces)
        in_pieces += p->contains(*x) ? 1 : 0;
      EXPECT_GE(in_pieces, 1);
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(nonempty, 300);
  EXPECT_GT(split, 30);
  std::cout << nonempty << " non-empty results, " << split << " split, " << checked_in
            << " points checked in, " << checked_out << " out\n";
}

TEST(PolygonBooleans, SampleAndNearestLieInTheRegion) {
  int regions = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Gen g(seed * 40503u + 3);
    const Scenario s = random_scenario(g);
    if (s.restrictions.empty()) continue;
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.text);
    const Domain& d = *s.domain;
    const RegionPtr r = apply_all(s);
    if (r->empty() || r->measure() == 0) continue;
    ++regions;
    intervote::Rng rng(seed), again(seed);
    std::vector<Point> samples;
    for (int k = 0; k < 40; ++k) {
      samples.push_back(*r->sample(rng));
      EXPECT_EQ(samples.back(), *r->sample(again));  // the caller's generator alone decides
      ASSERT_TRUE(r->contains(samples.back()));
    }
    for (int k = 0; k < 40; ++k) {
      Point x = uniform_in(g, d, intervote::whole(d));
      const auto q = r->nearest(x);
      ASSERT_TRUE(q);
      ASSERT_TRUE(r->contains(*q)) << describe(x) << " -> " << describe(*q);
      const double dq = intervote::normalized_distance(d, *q, x);
      if (r->contains(x)) {
        EXPECT_EQ(dq, 0.0);
      }
      for (const Point& p : samples)
        ASSERT_LE(dq, intervote::normalized_distance(d, p, x) + 1e-12)
            << describe(x) << " -> " << describe(*q) << ", but " << describe(p) << " is nearer";
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(regions, 150);
}

// classify(box) of restrictions and regions is certified: inside means every point of the box
// is admitted (contained), outside that no interior point is.
TEST(PolygonBooleans, ClassifyIsCertified) {
  using intervote::Verdict;
  int decided = 0, boundary = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Gen g(seed * 97u + 11);
    const Scenario s = random_scenario(g);
    if (s.restrictions.empty()) continue;
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.text);
    const Domain& d = *s.domain;
    const RegionPtr r = apply_all(s);
    for (int k = 0; k < 30; ++k) {
      // A random box of the proposal, degenerate on some component now and then.
      Box b;
      for (std::size_t q = 0; q < d.size(); ++q) {
        const double e = extent(d[q], s.proposal[q]);
        double lo = s.proposal[q].lo + g.u() * e;
        double len = g.chance(0.1) ? 0.0 : g.u() * (s.proposal[q].lo + e - lo);
        if (d[q].circular) {
          len = std::min(len, d[q].width() * 0.999);
          lo = on_circle(d[q], lo);
          b.push_back({lo, on_circle(d[q], lo + len)});
        } else {
          b.push_back({lo, std::min(lo + len, s.proposal[q].hi)});
        }
      }
      std::vector<Verdict> verdicts;
      for (const RestrictionPtr& x : s.restrictions)
        verdicts.push_back(x->classify(b));
      const Verdict own = r->classify(b);
      for (Verdict v : verdicts)
        (v == Verdict::boundary ? boundary : decided) += 1;
      bool degenerate = false;
      for (const Interval& v : b)
        degenerate = degenerate || v.degenerate();
      for (int m = 0; m < 25; ++m) {
        // Points of the box (strictly inside it on its non-degenerate components).
        Point x;
        for (std::size_t q = 0; q < d.size(); ++q) {
          const double e = extent(d[q], b[q]);
          const double t = b[q].lo + (e > 0 ? g.uni(1e-9, 1 - 1e-9) * e : 0.0);
          x.push_back(d[q].circular ? on_circle(d[q], t) : t);
        }
        for (std::size_t q = 0; q < s.restrictions.size(); ++q) {
          if (verdicts[q] == Verdict::inside) {
            EXPECT_TRUE(s.restrictions[q]->admits(x)) << describe(b) << " " << describe(x);
          }
          if (verdicts[q] == Verdict::outside && !degenerate) {
            EXPECT_FALSE(s.restrictions[q]->admits(x)) << describe(b) << " " << describe(x);
          }
        }
        if (own == Verdict::inside) {
          EXPECT_TRUE(r->contains(x)) << describe(b) << " " << describe(x);
        }
        if (own == Verdict::outside && !degenerate) {
          EXPECT_FALSE(r->contains(x)) << describe(b) << " " << describe(x);
        }
      }
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(decided, 1000);
  std::cout << decided << " boxes decided, " << boundary << " on a boundary\n";
}

}  // namespace
