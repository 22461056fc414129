// Property tests of the box algebra over random boxes and restrictions (fixed seeds). Expected
// values come from an independent route (property_support.hpp): per-component overlap lengths
// computed by rotating arcs, own point membership, own connectivity and gap computations.
//
// Half of the cases use integer bounds (exact arithmetic, so boundaries, touching boxes and
// degenerate intervals are checked exactly); the other half use arbitrary doubles, checked with
// a relative tolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <numeric>

#include "intervote/random.hpp"
#include "property_support.hpp"

namespace {

using namespace ivprop;

// ---- the property -------------------------------------------------------------------------------

// What the random cases covered, so that a weak generator cannot pass silently.
struct Coverage {
  int nonempty = 0, emptied = 0, split = 0, many_boxes = 0, through_seam = 0, degenerate = 0;
  int circular = 0;
};

void check_case(std::uint64_t seed, Coverage& cov) {
  Gen g(seed);
  const bool grid = seed % 2 == 0;
  const auto dom = random_domain(g, grid);
  const Domain& d = *dom;
  const Box a = random_proposal(g, d, grid);
  std::vector<std::shared_ptr<BoxRestriction>> rs;
  const long k = g.integer(1, 3);
  for (long i = 0; i < k; ++i)
    rs.push_back(random_restriction(g, dom, grid));
  SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + describe(d, a, rs));

  Measurer m{d, {}};
  double scale = 1;
  for (std::size_t i = 0; i < d.size(); ++i) {
    m.full.push_back(!a[i].degenerate());
    if (m.full.back()) scale *= extent(d[i], a[i]);
  }
  const double vol_tol = 1e-9 * std::max(1.0, scale);
  auto tol_of = [&](const Component& c) { return grid ? 0.0 : 1e-9 * c.width(); };

  // The values a bound of a result may take on component i.
  auto known_bound = [&](std::size_t i, double x) {
    if (x == d[i].min || x == d[i].max || x == a[i].lo || x == a[i].hi) return true;
    for (const auto& r : rs)
      if (x == r->box()[i].lo || x == r->box()[i].hi) return true;
    return false;
  };

  RegionPtr region = std::make_shared<BoxRegion>(dom, a);
  bool only_forbid = true;  // so far
  for (const auto& r : rs) {
    only_forbid = only_forbid && r->mode() == Mode::forbid;
    double expected = 0;
    for (const Box& b : boxes_of(region)) {
      const double met = m.meet(b, r->box());
      expected += r->mode() == Mode::keep ? met : m.vol(b) - met;
    }
    const std::size_t boxes_before = boxes_of(region).size();
    const double volume_before = region->measure();
    // On the grid (exact), a restriction that changes nothing returns the region itself: a
    // forbidden box that misses every box on some component (meets an interval of positive
    // width in no length, or a single value not at all), a kept box containing every box.
    bool unchanged = grid;
    for (const Box& b : boxes_of(region)) {
      if (r->mode() == Mode::forbid) {
        bool misses = false;
        for (std::size_t i = 0; i < d.size(); ++i)
          misses = misses || (b[i].degenerate() ? !member(d[i], r->box()[i], b[i].lo, 0)
                                                : overlap(d[i], b[i], r->box()[i]) == 0);
        unchanged = unchanged && misses;
      } else {
        for (std::size_t i = 0; i < d.size(); ++i)
          unchanged = unchanged && inside(d[i], b[i], r->box()[i], 0);
      }
    }
    const RegionPtr before = region;
    region = r->apply(region);
    if (unchanged) {
      ASSERT_EQ(region.get(), before.get())
          << "a restriction that changes nothing made a new region";
    }
    const auto& boxes = boxes_of(region);
    // A forbidden box that takes no volume leaves the boxes as they were (no needless slabs).
    if (r->mode() == Mode::forbid && volume_before > 0 && expected == volume_before &&
        std::all_of(m.full.begin(), m.full.end(), [](bool f) { return f; })) {
      ASSERT_EQ(boxes.size(), boxes_before) << "a restriction that removes nothing split boxes";
    }
    // The measure is the proposal's minus what the forbidden box took (or what the kept box
    // kept), step by step.
    double got = 0;
    for (const Box& b : boxes)
      got += m.vol(b);
    ASSERT_NEAR(got, expected, vol_tol);
    if (std::all_of(m.full.begin(), m.full.end(), [](bool f) { return f; })) {
      ASSERT_NEAR(region->measure(), expected, vol_tol);
    }
    // Every box is well formed and inside the proposal, and every bound is exact: one of the
    // bounds it was computed from (the proposal's, the restrictions', the domain's), selected,
    // never shifted by the period.
    for (const Box& b : boxes) {
      ASSERT_EQ(b.size(), d.size());
      for (std::size_t i = 0; i < d.size(); ++i) {
        const Component& c = d[i];
        if (c.circular) {
          ASSERT_GE(b[i].lo, c.min);
          ASSERT_LT(b[i].lo, c.max);
          ASSERT_GE(b[i].hi, c.min);
          ASSERT_LE(b[i].hi, c.max);
        } else {
          ASSERT_LE(b[i].lo, b[i].hi);
          ASSERT_GE(b[i].lo, c.min);
          ASSERT_LE(b[i].hi, c.max);
        }
        ASSERT_TRUE(known_bound(i, b[i].lo)) << "component " << i << " lo " << b[i].lo;
        ASSERT_TRUE(known_bound(i, b[i].hi)) << "component " << i << " hi " << b[i].hi;
        ASSERT_TRUE(inside(c, b[i], a[i], tol_of(c)))
            << "component " << i << " [" << b[i].lo << "," << b[i].hi << "]";
        // cl(A \ R) is full-dimensional in A: forbidding never leaves a lower-dimensional box
        // (a face of R touching A lies in the closure of the rest).
        if (only_forbid && m.full[i]) {
          ASSERT_GT(extent(c, b[i]), 0.0) << "degenerate box on component " << i;
        }
      }
    }
    // Boxes are disjoint: their interiors (within the proposal's dimensions) do not overlap.
    for (std::size_t x = 0; x < boxes.size(); ++x)
      for (std::size_t y = x + 1; y < boxes.size(); ++y) {
        bool apart = false;
        for (std::size_t i = 0; i < d.size() && !apart; ++i)
          apart = m.full[i] && overlap(d[i], boxes[x][i], boxes[y][i]) <= tol_of(d[i]);
        ASSERT_TRUE(apart) << "boxes " << x << " and " << y << " overlap";
      }
  }

  const auto& boxes = boxes_of(region);
  auto admitted = [&](const Point& p) {
    for (const auto& r : rs)
      if (!r->admits(p)) return false;
    return true;
  };
  auto in_proposal = [&](const Point& p) {
    for (std::size_t i = 0; i < d.size(); ++i)
      if (!member(d[i], a[i], p[i], tol_of(d[i]))) return false;
    return true;
  };

  // Every sampled point of every piece satisfies every restriction and lies in the proposal.
  const auto pieces = region->pieces();
  (region->empty() ? cov.emptied : cov.nonempty)++;
  cov.split += pieces.size() > 1 ? 1 : 0;
  cov.many_boxes += boxes.size() > 2 ? 1 : 0;
  cov.degenerate +=
      std::any_of(a.begin(), a.end(), [](const Interval& v) { return v.degenerate(); });
  bool circ = false, seam = false;
  for (std::size_t i = 0; i < d.size(); ++i) {
    circ = circ || d[i].circular;
    for (const Box& b : boxes)
      seam = seam || (d[i].circular && b[i].lo > b[i].hi && b[i].hi > d[i].min);
  }
  cov.circular += circ;
  cov.through_seam += seam;
  intervote::Rng rng(seed);
  std::size_t counted = 0;
  for (const RegionPtr& piece : pieces) {
    counted += piece->size();
    for (int t = 0; t < 8; ++t) {
      const auto p = piece->sample(rng);
      ASSERT_TRUE(p.has_value());
      EXPECT_TRUE(admitted(*p)) << "library sample";
      EXPECT_TRUE(in_proposal(*p));
      EXPECT_TRUE(region->contains(*p));
    }
    for (const Box& b : boxes_of(piece)) {
      for (int t = 0; t < 4; ++t) {
        const Point p = wrapped(d, point_in(g, d, b));
        EXPECT_TRUE(admitted(p)) << "own sample";
        EXPECT_TRUE(in_proposal(p));
        EXPECT_TRUE(piece->contains(p));
      }
      if (grid) {  // corners are exact: they belong to the closure
        Point lo, hi;
        for (const Interval& v : b) {
          lo.push_back(v.lo);
          hi.push_back(v.hi);
        }
        EXPECT_TRUE(admitted(wrapped(d, lo))) << "corner";
        EXPECT_TRUE(admitted(wrapped(d, hi))) << "corner";
      }
    }
  }
  ASSERT_EQ(counted, boxes.size()) << "pieces partition the boxes";

  // Completeness: a point of the proposal that clearly satisfies every restriction is kept.
  for (int t = 0; t < 40; ++t) {
    Point p = point_in(g, d, a);
    if (grid && t % 2 == 0)  // integer points hit boundaries exactly
      for (std::size_t i = 0; i < d.size(); ++i) {
        // On the unrolled line: an arc is lo .. lo + extent.
        const double lo = std::ceil(a[i].lo), hi = std::floor(a[i].lo + extent(d[i], a[i]));
        if (!a[i].degenerate() && lo <= hi) p[i] = value(g, true, lo, hi);
      }
    p = wrapped(d, p);
    bool strong = in_proposal(p);
    for (const auto& r : rs) {
      const Box& rb = r->box();
      if (r->mode() == Mode::keep) {
        for (std::size_t i = 0; i < d.size(); ++i)
          strong = strong && clearly_inside(d[i], rb[i], p[i], tol_of(d[i]));
      } else {
        bool out = false;
        for (std::size_t i = 0; i < d.size(); ++i)
          out = out || clearly_outside(d[i], rb[i], p[i], tol_of(d[i]));
        strong = strong && out;
      }
    }
    if (strong) {
      EXPECT_TRUE(region->contains(p))
          << ::testing::PrintToString(p) << " satisfies every restriction but was dropped";
    }
  }

  // Pieces: connected inside, apart from each other (exact on the grid); canonical order;
  // tight hulls.
  for (std::size_t x = 0; x < pieces.size(); ++x) {
    const auto& pb = boxes_of(pieces[x]);
    if (grid) {
      std::vector<std::size_t> parent(pb.size());
      std::iota(parent.begin(), parent.end(), std::size_t{0});
      std::function<std::size_t(std::size_t)> root = [&](std::size_t i) {
        return parent[i] == i ? i : parent[i] = root(parent[i]);
      };
      for (std::size_t i = 0; i < pb.size(); ++i)
        for (std::size_t j = i + 1; j < pb.size(); ++j)
          if (boxes_touch(d, pb[i], pb[j])) parent[root(i)] = root(j);
      for (std::size_t i = 1; i < pb.size(); ++i)
        EXPECT_EQ(root(i), root(0)) << "piece " << x << " is not connected";
      for (std::size_t y = x + 1; y < pieces.size(); ++y)
        for (const Box& b1 : pb)
          for (const Box& b2 : boxes_of(pieces[y]))
            EXPECT_FALSE(boxes_touch(d, b1, b2)) << "pieces " << x << " and " << y << " touch";
    }
    const Box h = pieces[x]->hull();
    for (std::size_t i = 0; i < d.size(); ++i) {
      std::vector<Interval> parts;
      for (const Box& b : pb) {
        parts.push_back(b[i]);
        EXPECT_TRUE(inside(d[i], b[i], h[i], tol_of(d[i]))) << "hull misses a box";
      }
      EXPECT_TRUE(known_bound(i, h[i].lo) && known_bound(i, h[i].hi)) << "hull bound computed";
      if (d[i].circular) {
        EXPECT_NEAR(extent(d[i], h[i]), covering_width(d[i], parts), 1e-9 * d[i].width())
            << "hull not tight on component " << i;
      } else {
        double lo = parts[0].lo, hi = parts[0].hi;
        for (const Interval& v : parts)
          lo = std::min(lo, v.lo), hi = std::max(hi, v.hi);
        EXPECT_EQ(h[i].lo, lo);
        EXPECT_EQ(h[i].hi, hi);
      }
    }
    if (x > 0) {
      const Box prev = pieces[x - 1]->hull();
      bool ordered = true;
      for (std::size_t i = 0; i < d.size(); ++i)
        if (prev[i].lo != h[i].lo) {
          ordered = prev[i].lo < h[i].lo;
          break;
        }
      EXPECT_TRUE(ordered) << "pieces out of canonical order";
    }
  }
}

TEST(Property, RandomBoxesAndRestrictions) {
  Coverage cov;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    check_case(seed, cov);
    if (::testing::Test::HasFailure()) break;  // one counterexample is enough to read
  }
  std::printf(
      "coverage: nonempty %d, emptied %d, split %d, >2 boxes %d, circular %d, "
      "through the seam %d, degenerate proposal %d\n",
      cov.nonempty, cov.emptied, cov.split, cov.many_boxes, cov.circular, cov.through_seam,
      cov.degenerate);
  EXPECT_GT(cov.nonempty, 1000);
  EXPECT_GT(cov.emptied, 50);
  EXPECT_GT(cov.split, 150);
  EXPECT_GT(cov.many_boxes, 150);
  EXPECT_GT(cov.through_seam, 100);
  EXPECT_GT(cov.degenerate, 100);
}

}  // namespace
