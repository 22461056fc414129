// Polygon regions whose parts meet across a seam: the hull holds every point the region holds,
// its samples included, even a part a hair past the seam; pieces join parts across it.

#include <gtest/gtest.h>

#include "cgal_support.hpp"
#include "intervote/linear/polytope.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/restriction.hpp"

namespace {

using namespace ivcgal;
using Mode = PolygonRestriction::Mode;

TEST(PolygonHull, PartAHairPastTheSeamIsInTheHull) {
  // A fuzzing finding. Over (c1, c0), c0 circular on [0, 10]: the outer ring P1 P2 P3 and the
  // hole P1 Q2 Q3 share P1 = (-15.75, -4.375); P3 = (-15.25, 1.09e-303) and Q3 = (-15.25, 2e-226)
  // are a hair apart, and the hole lies above its edge Q3 P1, the outer ring's interior above
  // P3 P1. What is kept is the sliver between those edges: c1 in [-15.75, -15.25], c0 from
  // -4.375 (5.625 on the circle) through the seam to at most 2e-226. 10 + 1e-226 rounds to 10,
  // and the hull kept c0 = [5.625, 10]: P3, which the region holds and sample() returns, was
  // outside it.
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", 0, 10, true}, {"c1", -16, -15, true}});
  const double tip = 1.0938463305820285e-303, hair = 1.9947980093491538e-226;
  const auto k = std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{"c1", "c0"},
      Ring{{-15.75, -4.375}, {-15.625, 3.75}, {-15.25, tip}},
      std::vector<Ring>{{{-15.75, -4.375}, {-15.625, 13.75}, {-15.25, hair}}}, Mode::keep);
  const RegionPtr r = k->apply(std::make_shared<BoxRegion>(d, Box{{0, 10}, {-16, -15}}));
  ASSERT_FALSE(r->empty());
  // P3 is not in the hole (the hole meets c1 = -15.25 only at Q3).
  const Point vertex{tip, -15.25};
  ASSERT_TRUE(r->contains(vertex));
  const Box h = r->hull();
  EXPECT_TRUE(intervote::contains(*d, h, vertex));
  // From P1 (5.625 on the circle) through the seam to the sliver's end, before Q3.
  EXPECT_EQ(h[0].lo, 5.625);
  EXPECT_GT(h[0].hi, tip);
  EXPECT_LE(h[0].hi, hair);
  EXPECT_EQ(h[1], (Interval{-15.75, -15.25}));
  for (const RegionPtr& p : r->pieces()) {
    if (p->contains(vertex)) {
      EXPECT_TRUE(intervote::contains(*d, p->hull(), vertex));
    }
  }
  intervote::Rng rng(32);
  for (int n = 0; n < 20; ++n) {
    const auto x = r->sample(rng);
    ASSERT_TRUE(x);
    EXPECT_TRUE(r->contains(*x));
    EXPECT_TRUE(intervote::contains(*d, h, *x)) << describe(*x);
  }
}

TEST(PolygonPieces, ManyPartsJoinAcrossTheSeam) {
  // Boxes x in [0, 1] times heading [9k, 9k + 4] (k = 1..38) and [350, 2], which the band cuts
  // into two rectangles that meet only at heading 360 = 0: 40 polygons, enough for the sweep,
  // which runs over the heading (every pair overlaps on x). No two boxes meet: 39 pieces, each
  // box's own, in canonical order (by heading's lower bound).
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, 1, false}, {"heading", 0, 360, true}});
  std::vector<Box> boxes{{{0, 1}, {350, 2}}}, expected;
  for (int k = 1; k <= 38; ++k)
    boxes.push_back({{0, 1}, {9.0 * k, 9.0 * k + 4}});
  expected.assign(boxes.begin() + 1, boxes.end());
  expected.push_back(boxes.front());
  const auto r = PolygonRegion::from_boxes(d, 0, 1, boxes);
  ASSERT_EQ(r->size(), 40u);
  std::vector<Box> hulls;
  for (const RegionPtr& p : r->pieces())
    hulls.push_back(p->hull());
  EXPECT_EQ(hulls, expected);
  // [2, 9] joins [350, 2] (at 2) and [9, 13] (at 9): 38 pieces, that one last.
  boxes.push_back({{0, 1}, {2, 9}});
  const auto joined = PolygonRegion::from_boxes(d, 0, 1, boxes);
  const intervote::RegionList pieces = joined->pieces();
  ASSERT_EQ(pieces.size(), 38u);
  EXPECT_EQ(pieces.back()->hull(), (Box{{0, 1}, {350, 13}}));
}

}  // namespace

TEST(PolygonForbid, SegmentOnTheSeamLosesOnlyTheTriangleCrossingIt) {
  // A fuzzing finding (seed 4343). c0 circular on [-16, -14]; the triangle over (c1, c0) runs
  // from c0 = -15.5 past the seam to -13.875, so its convex route is two parts: c0 in
  // [-15.5, -14] and its copy one period down, on [-16, -15.875]. On the seam's line c0 = -16
  // (= -14) the triangle's interior is c1 in (-5.0769..., -4.5), where its long edge
  // 7.5 c0 - 1.625 c1 = -96.75 crosses c0 = -14: only that goes. Peeled part by part, the line
  // lost [-5.75, -5.077] as well.
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", -16, -14, true}, {"c1", -7, 3, false}});
  const auto r = std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{"c1", "c0"}, Ring{{-12, -15.5}, {-4.5, -15.5}, {-4.5, -13.875}},
      std::vector<Ring>{}, Mode::forbid);
  ASSERT_NE(r->convex_parts(), nullptr);
  EXPECT_EQ(r->convex_parts()->size(), 2u);
  const RegionPtr line = r->apply(std::make_shared<BoxRegion>(d, Box{{-16, -16}, {-5.75, 3}}));
  const double cross = -8.25 / 1.625;  // 7.5 (-14) - 1.625 c1 = -96.75
  for (double c1 : {-5.75, -5.5, cross - 0.01, -4.5, -4.0, 3.0})
    EXPECT_TRUE(line->contains({-16, c1})) << c1;
  for (double c1 : {cross + 0.01, -4.8, -4.51})
    EXPECT_FALSE(line->contains({-16, c1})) << c1;
}
