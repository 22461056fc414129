// AvoidObstacle's polygon restriction against plain geometry: the polygon holds every move that
// ends in the obstacle's cell, and no move more than its stated gap away from that set.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/sim/behaviors.hpp"
#include "intervote/sim/cell_polygon.hpp"
#include "intervote/sim/config.hpp"

namespace {

using intervote::Domain;
using intervote::Rng;
using intervote::sim::Cell;
using intervote::sim::Vec2;

// A domain reaching far enough that every cell of the tests is within reach.
const auto kDomain =
    std::make_shared<const Domain>(Domain({{"speed", 0, 4, false}, {"heading", 0, 360, true}}));

// Where the ray from p along h (degrees) enters and leaves the closed cell, by bisection on the
// membership of plain points (an independent route from the slabs of cell_polygon.cpp); false
// when it misses on a grid of 4096 speeds.
bool crossing(Vec2 p, double h, Cell c, double& in, double& out) {
  auto inside = [&](double s) {
    const Vec2 e = intervote::sim::moved(p, s, h);
    return e.x >= c.x && e.x <= c.x + 1 && e.y >= c.y && e.y <= c.y + 1;
  };
  const double top = 4;
  int first = -1, last = -1;
  for (int k = 0; k <= 4096; ++k)
    if (inside(top * k / 4096)) {
      if (first < 0) first = k;
      last = k;
    }
  if (first < 0) return false;
  auto edge = [&](double a, double b) {  // inside(a) != inside(b)
    const bool at_a = inside(a);
    for (int i = 0; i < 60; ++i) {
      const double m = (a + b) / 2;
      (inside(m) == at_a ? a : b) = m;
    }
    return (a + b) / 2;
  };
  in = first == 0 ? 0 : edge(top * (first - 1) / 4096, top * first / 4096);
  out = last == 4096 ? top : edge(top * last / 4096, top * (last + 1) / 4096);
  return true;
}

// Positions: anywhere in the unit cell, on its sides, its corners and the lines through them.
Vec2 position(Rng& rng, int kind) {
  const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
  switch (kind % 4) {
    case 0:
      return {u, v};
    case 1:
      return {u, 0.0};
    case 2:
      return {0.0, 0.0};
    default:
      return {0.25 * static_cast<double>(rng.index(5)), v};
  }
}

TEST(sim_polygon, HoldsEveryMoveThatEndsInTheCellAndLittleMore) {
  ASSERT_TRUE(intervote::sim::polygon_restriction_available());
  Rng rng(23);
  int forbidden = 0, admitted = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Vec2 p = position(rng, trial);
    const Cell c{static_cast<int>(rng.index(5)) - 2, static_cast<int>(rng.index(5)) - 2};
    if (c == (Cell{0, 0}) || (p.x < 1 && p.y < 1 && p.x > 0 && p.y > 0 && c == (Cell{0, 0})))
      continue;
    const auto poly = intervote::sim::cell_polygon(p, c);
    ASSERT_LE(poly.gap, intervote::sim::kCellPolygonTolerance);
    const auto r = intervote::sim::avoid_polygon_restriction(kDomain, p, c);
    ASSERT_TRUE(r);
    const auto view = intervote::sim::view_obstacle(p, c);
    for (int k = 0; k < 60; ++k) {
      const double h = rng.uniform(view.sector_lo, view.sector_hi);
      double in = 0, out = 0;
      if (!crossing(p, h, c, in, out)) continue;
      const double wrapped = std::fmod(h, 360.0);
      // Every move ending in the cell is forbidden, the ends of [in, out] included.
      for (double s : {in, out, in + (out - in) * rng.uniform(0, 1)}) {
        EXPECT_FALSE(r->admits({s, wrapped}))
            << "p (" << p.x << ", " << p.y << "), cell (" << c.x << ", " << c.y << "), move (" << s
            << ", " << h << ")";
        ++forbidden;
      }
      // Moves farther than the tolerance (and the grid's rounding) from it are admitted.
      const double slack = intervote::sim::kCellPolygonTolerance + 0x1p-18;
      for (double s : {in - slack, out + slack})
        if (s >= 0 && s <= 4) {
          EXPECT_TRUE(r->admits({s, wrapped}))
              << "p (" << p.x << ", " << p.y << "), cell (" << c.x << ", " << c.y << "), move ("
              << s << ", " << h << ")";
          ++admitted;
        }
    }
  }
  EXPECT_GT(forbidden, 10000);  // both sides were seen
  EXPECT_GT(admitted, 5000);
}

TEST(sim_polygon, AdmitsEveryHeadingOutsideTheSector) {
  // Headings a little past the sector's bounds never reach the cell: admitted at every speed.
  Rng rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec2 p{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Cell c{static_cast<int>(rng.index(5)) - 2, static_cast<int>(rng.index(5)) - 2};
    if (c == (Cell{0, 0})) continue;
    const auto r = intervote::sim::avoid_polygon_restriction(kDomain, p, c);
    const auto view = intervote::sim::view_obstacle(p, c);
    for (double h : {view.sector_lo - 0.01, view.sector_hi + 0.01})
      for (double s = 0; s <= 4; s += 0.125)
        EXPECT_TRUE(r->admits({s, std::fmod(h + 360, 360.0)})) << s << ", " << h;
  }
}

TEST(sim_polygon, RestrictedRegionKeepsTheAdmittedMoves) {
  // As the exact restriction's hand-made case: passing over the cell stays possible.
  const auto domain =
      std::make_shared<const Domain>(intervote::sim::action_domain(intervote::sim::SimConfig{}));
  const Vec2 p{0.5, 0.5};
  const auto r = intervote::sim::avoid_polygon_restriction(domain, p, Cell{1, 0});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind(), "polygon");
  const auto whole = std::make_shared<intervote::BoxRegion>(domain, intervote::whole(*domain));
  const auto region = r->apply(whole);
  EXPECT_FALSE(region->contains({1, 90}));    // ends at (1.5, 0.5)
  EXPECT_FALSE(region->contains({0.5, 90}));  // ends at (1, 0.5), on the cell's side
  EXPECT_TRUE(region->contains({0.49, 90}));
  EXPECT_TRUE(region->contains({1, 0}));
  // Out of reach: no restriction.
  EXPECT_FALSE(intervote::sim::avoid_polygon_restriction(domain, p, Cell{4, 0}));
}

}  // namespace
