// AvoidObstacle's exact restriction against plain geometry: it forbids exactly the moves whose end
// lies in the obstacle's cell, and its box classification is certified.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/sim/behaviors.hpp"
#include "intervote/sim/config.hpp"

namespace {

using intervote::Box;
using intervote::Domain;
using intervote::Rng;
using intervote::Verdict;
using intervote::sim::Cell;
using intervote::sim::Vec2;

const auto kDomain =
    std::make_shared<const Domain>(intervote::sim::action_domain(intervote::sim::SimConfig{}));

// Where the move ends relative to the cell: +1 strictly inside, -1 strictly outside, 0 within
// `eps` of its boundary.
int where(Vec2 p, double s, double h, Cell c, double eps = 1e-9) {
  const Vec2 e = intervote::sim::moved(p, s, h);
  const double dx = std::min(e.x - c.x, c.x + 1 - e.x), dy = std::min(e.y - c.y, c.y + 1 - e.y);
  const double m = std::min(dx, dy);  // > 0 inside, < 0 outside
  if (m > eps) return 1;
  if (m < -eps) return -1;
  return 0;
}

TEST(sim_exact, AdmitsExactlyTheMovesThatDoNotEndInTheCell) {
  ASSERT_TRUE(intervote::sim::exact_restriction_available());
  Rng rng(11);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 p{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Cell c{static_cast<int>(rng.index(5)) - 2, static_cast<int>(rng.index(5)) - 2};
    if (c == (Cell{0, 0})) continue;
    const auto r = intervote::sim::avoid_exact_restriction(kDomain, p, c);
    ASSERT_EQ(r->kind(), "nonlinear");
    for (int k = 0; k < 40; ++k) {
      // Half the points aimed around the cell (so that many end inside), half anywhere.
      double s, h;
      if (k % 2 == 0) {
        const Vec2 e{c.x + rng.uniform(-0.5, 1.5), c.y + rng.uniform(-0.5, 1.5)};
        s = intervote::sim::distance(p, e);
        h = intervote::sim::bearing(p, e);
        if (s > 3) continue;
      } else {
        s = rng.uniform(0, 3);
        h = rng.uniform(0, 360);
      }
      const int w = where(p, s, h, c);
      if (w == 0) continue;
      EXPECT_EQ(r->admits({s, h}), w < 0) << "p (" << p.x << ", " << p.y << "), cell (" << c.x
                                          << ", " << c.y << "), move (" << s << ", " << h << ")";
      (w > 0 ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 1000);  // the cross-check saw both sides
  EXPECT_GT(outside, 1000);
}

TEST(sim_exact, ClassificationOfBoxesIsCertified) {
  Rng rng(5);
  int proved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Cell c{static_cast<int>(rng.index(3)) - 1, static_cast<int>(rng.index(3)) - 1};
    if (c == (Cell{0, 0})) continue;
    const auto r = intervote::sim::avoid_exact_restriction(kDomain, p, c);
    for (int k = 0; k < 20; ++k) {
      const double s0 = rng.uniform(0, 2.8), h0 = rng.uniform(0, 350);
      const double ds = rng.uniform(0.001, 0.2), dh = rng.uniform(0.01, 10);
      const Box b{{s0, s0 + ds}, {h0, h0 + dh}};
      const Verdict v = r->classify(b);
      if (v == Verdict::boundary) continue;
      ++proved;
      // inside: every move of the box is admitted (none ends inside the cell); outside: none is.
      for (int q = 0; q < 50; ++q) {
        const double s = rng.uniform(s0, s0 + ds), h = rng.uniform(h0, h0 + dh);
        const int w = where(p, s, h, c, 0);
        if (v == Verdict::inside) {
          ASSERT_LE(w, 0);
        } else {
          ASSERT_GE(w, 0);
        }
      }
    }
  }
  EXPECT_GT(proved, 1000);
}

TEST(sim_exact, LiesWithinTheBoxRestriction) {
  // The paper's box forbids at least every move the exact set forbids: whatever the box admits
  // (off its boundary), the exact restriction admits too.
  Rng rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec2 p{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Cell c{static_cast<int>(rng.index(5)) - 2, static_cast<int>(rng.index(5)) - 2};
    if (c == (Cell{0, 0})) continue;
    const auto exact = intervote::sim::avoid_exact_restriction(kDomain, p, c);
    const auto box =
        intervote::sim::avoid_box_restriction(kDomain, intervote::sim::view_obstacle(p, c));
    for (int k = 0; k < 100; ++k) {
      const double s = rng.uniform(0, 3), h = rng.uniform(0, 360);
      if (!box || box->admits({s, h})) {
        EXPECT_TRUE(exact->admits({s, h}) || where(p, s, h, c) == 0);
      }
    }
  }
}

TEST(sim_exact, RestrictedRegionKeepsTheAdmittedMoves) {
  // Applied to the whole action domain, the region contains a move exactly when it is admitted.
  const Vec2 p{0.5, 0.5};
  const Cell c{1, 0};
  const auto r = intervote::sim::avoid_exact_restriction(kDomain, p, c);
  const auto whole = std::make_shared<intervote::BoxRegion>(kDomain, intervote::whole(*kDomain));
  const auto region = r->apply(whole);
  ASSERT_FALSE(region->empty());
  EXPECT_FALSE(region->contains({1, 90}));  // ends at (1.5, 0.5)
  EXPECT_TRUE(region->contains({2, 90}));   // ends at (2.5, 0.5): passes over the cell
  EXPECT_TRUE(region->contains({0.4, 90}));
  EXPECT_TRUE(region->contains({1, 0}));
}

}  // namespace
