// Polygon restrictions and regions on cases computed by hand: a box minus a hexagon, a polygon
// with a hole, polygons across the heading seam, the seam merge of pieces, discrete proposals,
// lower-dimensional results, and rejected input.

#include <gtest/gtest.h>

#include <cmath>

#include "cgal_support.hpp"
#include "intervote/cgal/exact.hpp"
#include "intervote/error.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/restriction.hpp"

namespace {

using namespace ivcgal;
using intervote::InputError;
using intervote::Verdict;
using Mode = PolygonRestriction::Mode;

const auto kMotion = std::make_shared<const Domain>(
    std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
const auto kSquare = std::make_shared<const Domain>(
    std::vector<Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});

RegionPtr box_region(const std::shared_ptr<const Domain>& d, Box b) {
  return std::make_shared<BoxRegion>(d, std::move(b));
}

std::shared_ptr<PolygonRestriction> poly(const std::shared_ptr<const Domain>& d,
                                         const std::array<std::string, 2>& over, const Ring& outer,
                                         Mode mode, const std::vector<Ring>& holes = {}) {
  return std::make_shared<PolygonRestriction>(d, over, outer, holes, mode);
}

std::vector<Box> piece_hulls(const RegionPtr& r) {
  std::vector<Box> out;
  for (const RegionPtr& p : r->pieces())
    out.push_back(p->hull());
  return out;
}

// The hexagon of the benchmark: [1, 2] x [30, 60] with two triangles of height 0.5: area 45.
const Ring kHexagon{{1, 30}, {2, 30}, {2.5, 45}, {2, 60}, {1, 60}, {0.5, 45}};

// The exact types, complete through exact.hpp: a restriction's plane and set, a region's cells.
TEST(PolygonCases, ExactAccessors) {
  const PolygonRestriction r(kMotion, {"heading", "speed"}, Ring{{10, 0}, {20, 0}, {20, 1}}, {},
                             PolygonRestriction::Mode::forbid);
  EXPECT_EQ(r.plane().first(), 0u);  // the plane's order (speed, heading), not the field's
  EXPECT_EQ(r.plane().y().name, "heading");
  EXPECT_EQ(r.set().area(), intervote::cgal::FT(5));
  const std::vector<Box> one{{{0, 1}, {0, 10}}};
  const auto p = PolygonRegion::from_boxes(kMotion, 0, 1, one);
  ASSERT_EQ(p->polygon_cells().size(), 1u);
  EXPECT_EQ(p->polygon_cells().front().shape->area(), intervote::cgal::FT(10));
  EXPECT_TRUE(p->thin_parts().empty());
}

TEST(PolygonCases, BoxMinusHexagon) {
  const auto r = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::forbid);
  const RegionPtr out = r->apply(box_region(kMotion, {{0, 3}, {0, 90}}));
  // Convex parts of the hexagon, peeled from the box by the linear solver.
  EXPECT_EQ(out->kind(), "polytope");
  EXPECT_DOUBLE_EQ(out->measure(), 270.0 - 45.0);
  ASSERT_EQ(out->pieces().size(), 1u);
  EXPECT_EQ(out->hull(), (Box{{0, 3}, {0, 90}}));
  EXPECT_FALSE(out->contains({1.5, 45}));
  EXPECT_TRUE(out->contains({2.5, 45}));  // a vertex of the hexagon: the closure keeps it
  EXPECT_TRUE(out->contains({1.5, 30}));
  EXPECT_TRUE(out->contains({0, 0}));
  EXPECT_FALSE(out->contains({1.5, 91}));
  EXPECT_FALSE(r->admits({1.5, 45}));
  EXPECT_TRUE(r->admits({2.5, 45}));
  EXPECT_TRUE(r->admits({0.5, 100}));
  // From the centre the nearest points are the middles of the two horizontal edges (15 degrees
  // of 360 away, much nearer than 1 of 3 in speed).
  const auto near = out->nearest({1.5, 45});
  ASSERT_TRUE(near);
  EXPECT_DOUBLE_EQ((*near)[0], 1.5);
  EXPECT_TRUE((*near)[1] == 30 || (*near)[1] == 60) << (*near)[1];
  // Keeping the hexagon instead leaves the hexagon.
  const auto k = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::keep);
  const RegionPtr kept = k->apply(box_region(kMotion, {{0, 3}, {0, 90}}));
  EXPECT_DOUBLE_EQ(kept->measure(), 45.0);
  EXPECT_EQ(kept->hull(), (Box{{0.5, 2.5}, {30, 60}}));
  // A box restriction after the polygon: the upper half of the heading range goes.
  const RegionPtr half = out->forbid({{0, 3}, {45, 90}});
  EXPECT_DOUBLE_EQ(half->measure(), 135.0 - 22.5);
  EXPECT_EQ(half->hull(), (Box{{0, 3}, {0, 45}}));
  ASSERT_EQ(half->pieces().size(), 1u);
}

TEST(PolygonCases, ClassifyBoxesAgainstTheHexagon) {
  const auto r = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::forbid);
  EXPECT_EQ(r->classify({{1.2, 1.8}, {40, 50}}), Verdict::outside);  // inside R
  EXPECT_EQ(r->classify({{0, 0.4}, {0, 360}}), Verdict::inside);
  EXPECT_EQ(r->classify({{0, 1}, {40, 50}}), Verdict::boundary);
  EXPECT_EQ(r->classify({{0, 0.5}, {45, 90}}), Verdict::inside);  // touches a vertex only
  const auto k = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::keep);
  EXPECT_EQ(k->classify({{1.2, 1.8}, {40, 50}}), Verdict::inside);
  EXPECT_EQ(k->classify({{0, 0.4}, {0, 360}}), Verdict::outside);
  EXPECT_EQ(k->classify({{0, 1}, {40, 50}}), Verdict::boundary);
  // Degenerate boxes: a segment across the hexagon, a point on its boundary.
  EXPECT_EQ(k->classify({{1.5, 1.5}, {0, 90}}), Verdict::boundary);
  EXPECT_EQ(k->classify({{2.5, 2.5}, {45, 45}}), Verdict::inside);
  EXPECT_EQ(r->classify({{2.5, 2.5}, {45, 45}}), Verdict::inside);  // not in R's interior
  EXPECT_EQ(r->classify({{1.5, 1.5}, {40, 50}}), Verdict::outside);
}

TEST(PolygonCases, PolygonWithAHole) {
  const auto r = poly(kSquare, {"x", "y"}, {{1, 1}, {9, 1}, {9, 9}, {1, 9}}, Mode::keep,
                      {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}});
  const RegionPtr ring = r->apply(box_region(kSquare, {{0, 10}, {0, 10}}));
  EXPECT_DOUBLE_EQ(ring->measure(), 60.0);
  EXPECT_EQ(ring->hull(), (Box{{1, 9}, {1, 9}}));
  EXPECT_FALSE(ring->contains({5, 5}));
  EXPECT_TRUE(ring->contains({4, 5}));
  EXPECT_FALSE(r->admits({5, 5}));
  EXPECT_TRUE(r->admits({6, 6}));
  const auto near = ring->nearest({5, 5});
  ASSERT_TRUE(near);
  EXPECT_NEAR(intervote::normalized_distance(*kSquare, *near, {5, 5}), 0.1, 1e-15);
  EXPECT_TRUE(ring->contains(*near));
  // A strip through the middle cuts the ring into a lower and an upper U.
  const RegionPtr cut = ring->forbid({{0, 10}, {4.5, 5.5}});
  EXPECT_DOUBLE_EQ(cut->measure(), 54.0);
  EXPECT_EQ(piece_hulls(cut), (std::vector<Box>{{{1, 9}, {1, 4.5}}, {{1, 9}, {5.5, 9}}}));
  // The same strip as a forbidden polygon, after the ring.
  const auto strip =
      poly(kSquare, {"y", "x"}, {{4.5, -1}, {5.5, -1}, {5.5, 11}, {4.5, 11}}, Mode::forbid);
  EXPECT_EQ(piece_hulls(strip->apply(ring)), piece_hulls(cut));
}

TEST(PolygonCases, PolygonAcrossTheHeadingSeam) {
  // Heading from -10 to 10 (named first: the order of "over" is free), speed 0 to 3.
  const auto r =
      poly(kMotion, {"heading", "speed"}, {{-10, 0}, {10, 0}, {10, 3}, {-10, 3}}, Mode::forbid);
  const RegionPtr out = r->apply(box_region(kMotion, {{0, 3}, {0, 360}}));
  EXPECT_DOUBLE_EQ(out->measure(), 3.0 * 340);
  EXPECT_EQ(piece_hulls(out), (std::vector<Box>{{{0, 3}, {10, 350}}}));
  EXPECT_FALSE(r->admits({1, 5}));
  EXPECT_FALSE(r->admits({1, 355}));
  EXPECT_FALSE(r->admits({1, 0}));  // the seam is inside the forbidden set
  EXPECT_TRUE(r->admits({1, 10}));
  EXPECT_TRUE(r->admits({1, 180}));
  EXPECT_FALSE(out->contains({1, 0}));
  EXPECT_TRUE(out->contains({1, 350}));
  // Kept instead: [350, 360] and [0, 10] touch across the seam: one piece through it.
  const auto k =
      poly(kMotion, {"heading", "speed"}, {{-10, 0}, {10, 0}, {10, 3}, {-10, 3}}, Mode::keep);
  const RegionPtr in = k->apply(box_region(kMotion, {{0, 3}, {0, 360}}));
  EXPECT_DOUBLE_EQ(in->measure(), 60.0);
  EXPECT_EQ(in->size(), 2u);
  EXPECT_EQ(piece_hulls(in), (std::vector<Box>{{{0, 3}, {350, 10}}}));
  EXPECT_TRUE(in->contains({2, 0}));
  EXPECT_TRUE(k->admits({2, 0}));
  // A triangle across the seam, given with headings past 360.
  const auto tri = poly(kMotion, {"speed", "heading"}, {{0, 340}, {0, 380}, {3, 360}}, Mode::keep);
  const RegionPtr t = tri->apply(box_region(kMotion, {{0, 3}, {0, 360}}));
  EXPECT_DOUBLE_EQ(t->measure(), 60.0);
  EXPECT_EQ(piece_hulls(t), (std::vector<Box>{{{0, 3}, {340, 20}}}));
  EXPECT_TRUE(t->contains({3, 0}));
  EXPECT_TRUE(t->contains({1, 350}));
  EXPECT_FALSE(t->contains({2, 350}));
  // An arc through the seam as the proposal, the triangle forbidden.
  const auto tri_f =
      poly(kMotion, {"speed", "heading"}, {{0, 340}, {0, 380}, {3, 360}}, Mode::forbid);
  const RegionPtr rest = tri_f->apply(box_region(kMotion, {{0, 3}, {330, 30}}));
  EXPECT_DOUBLE_EQ(rest->measure(), 3.0 * 60 - 60.0);
  EXPECT_EQ(piece_hulls(rest), (std::vector<Box>{{{0, 3}, {330, 30}}}));
}

// fuzz_polygon (seed 27182): a point box on a circle's seam (c1 = -16, the min) and a forbidden
// polygon whose copy one period up ends on the max: the copy's facets read the point as -7, where
// it lies outside the polygon, so it stays (it was removed when read as -16).
TEST(PolygonCases, PointOnTheSeamOutsideTheCopy) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", 0, 9, false}, {"c1", -16, -7, true}});
  const auto r = poly(d, {"c0", "c1"},
                      {{-4.5, -19.9375}, {-3.9375, -13.75}, {6.75, -19.9375}, {-3.9375, -19.9375}},
                      Mode::forbid);
  EXPECT_TRUE(r->admits({1.125, -16}));
  EXPECT_FALSE(r->apply(box_region(d, {{1.125, 1.125}, {-16, -16}}))->empty());
}

// A polygon over several periods of two circular components: its copies overlap on the band
// (fuzz_polygon found such a polygon slow when the copies were joined one by one).
TEST(PolygonCases, StripOverThreePeriodsOfATorus) {
  const auto torus =
      std::make_shared<const Domain>(std::vector<Component>{{"u", 0, 1, true}, {"v", 0, 1, true}});
  // x <= y <= x + 0.5 for x in [0, 3]: on the torus, (v - u) mod 1 in [0, 0.5], half of it.
  const auto r = poly(torus, {"u", "v"}, {{0, 0}, {3, 3}, {3, 3.5}, {0, 0.5}}, Mode::keep);
  const RegionPtr out = r->apply(box_region(torus, {{0, 1}, {0, 1}}));
  EXPECT_DOUBLE_EQ(out->measure(), 0.5);
  EXPECT_TRUE(r->admits({0.25, 0.5}));   // v - u = 0.25
  EXPECT_FALSE(r->admits({0.5, 0.25}));  // -0.25
  EXPECT_TRUE(r->admits({0.9, 0.2}));    // -0.7, that is 0.3
  EXPECT_TRUE(out->contains({0.9, 0.2}));
  EXPECT_FALSE(out->contains({0.5, 0.25}));
}

TEST(PolygonCases, SeamMergeOfPieces) {
  // An arc through the seam split by a forbidden strip: [300, 20] stays one piece.
  const auto strip =
      poly(kMotion, {"speed", "heading"}, {{-1, 20}, {4, 20}, {4, 40}, {-1, 40}}, Mode::forbid);
  const RegionPtr out = strip->apply(box_region(kMotion, {{0, 3}, {300, 60}}));
  EXPECT_EQ(piece_hulls(out), (std::vector<Box>{{{0, 3}, {40, 60}}, {{0, 3}, {300, 20}}}));
  // The box path agrees.
  const auto as_box =
      BoxRestriction::from_bounds(kMotion, {{"heading", {20, 40}}}, BoxRestriction::Mode::forbid);
  EXPECT_EQ(piece_hulls(as_box->apply(box_region(kMotion, {{0, 3}, {300, 60}}))), piece_hulls(out));
  // Two boxes touching only at a corner across the seam are one piece, as in BoxRegion.
  const std::vector<Box> corner{{{0, 1}, {350, 360}}, {{1, 2}, {0, 10}}};
  const auto plane = intervote::cgal::Plane(*kMotion, 0, 1);  // exact.hpp's overload
  const RegionPtr p = PolygonRegion::from_boxes(kMotion, plane, corner);
  const RegionPtr b =
      std::make_shared<BoxRegion>(kMotion, intervote::BoxList(corner.begin(), corner.end()));
  ASSERT_EQ(b->pieces().size(), 1u);
  EXPECT_EQ(piece_hulls(p), piece_hulls(b));
  EXPECT_EQ(piece_hulls(p), (std::vector<Box>{{{0, 2}, {350, 10}}}));
  // Apart by a hair: two pieces.
  const std::vector<Box> apart{{{0, 1}, {350, 360}}, {{1.001, 2}, {0, 10}}};
  EXPECT_EQ(PolygonRegion::from_boxes(kMotion, plane, apart)->pieces().size(), 2u);
  // Touching at a vertex inside the band.
  const std::vector<Box> vertex{{{0, 1}, {0, 10}}, {{1, 2}, {10, 20}}};
  EXPECT_EQ(PolygonRegion::from_boxes(kMotion, plane, vertex)->pieces().size(), 1u);
}

TEST(PolygonCases, DiscreteProposals) {
  const auto forbid = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::forbid);
  const auto keep = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::keep);
  const RegionPtr centre = box_region(kMotion, {{1.5, 1.5}, {45, 45}});
  const RegionPtr vertex = box_region(kMotion, {{2.5, 2.5}, {45, 45}});
  const RegionPtr away = box_region(kMotion, {{0.2, 0.2}, {45, 45}});
  EXPECT_TRUE(forbid->apply(centre)->empty());
  EXPECT_TRUE(forbid->apply(vertex)->empty());  // a discrete value on R is removed (closed R)
  EXPECT_FALSE(forbid->apply(away)->empty());
  EXPECT_FALSE(keep->apply(centre)->empty());
  EXPECT_FALSE(keep->apply(vertex)->empty());
  EXPECT_TRUE(keep->apply(away)->empty());
  EXPECT_EQ(keep->apply(vertex)->hull(), (Box{{2.5, 2.5}, {45, 45}}));
  // A discrete speed over a heading range: a segment, cut by the hexagon.
  const RegionPtr seg = forbid->apply(box_region(kMotion, {{1.5, 1.5}, {0, 90}}));
  EXPECT_EQ(piece_hulls(seg), (std::vector<Box>{{{1.5, 1.5}, {0, 30}}, {{1.5, 1.5}, {60, 90}}}));
  EXPECT_EQ(seg->measure(), 0.0);
  EXPECT_TRUE(seg->contains({1.5, 20}));
  EXPECT_FALSE(seg->contains({1.5, 45}));
  intervote::Rng rng(7);
  for (int k = 0; k < 50; ++k) {
    const auto s = seg->sample(rng);
    ASSERT_TRUE(s);
    EXPECT_TRUE(seg->contains(*s));
  }
  const RegionPtr kept = keep->apply(box_region(kMotion, {{1.5, 1.5}, {0, 90}}));
  EXPECT_EQ(piece_hulls(kept), (std::vector<Box>{{{1.5, 1.5}, {30, 60}}}));
}

TEST(PolygonCases, KeptSetThatOnlyTouches) {
  // The triangle touches the box [0, 5]^2 along x = 5 from outside: a segment remains, as the
  // box path keeps [5, 5] x [0, 5] of a touching box.
  const auto tri = poly(kSquare, {"x", "y"}, {{5, 0}, {9, 2.5}, {5, 5}}, Mode::keep);
  const RegionPtr out = tri->apply(box_region(kSquare, {{0, 5}, {0, 5}}));
  EXPECT_EQ(piece_hulls(out), (std::vector<Box>{{{5, 5}, {0, 5}}}));
  EXPECT_EQ(out->measure(), 0.0);
  // Touching at one vertex only: a point.
  const auto corner = poly(kSquare, {"x", "y"}, {{5, 5}, {9, 6}, {6, 9}}, Mode::keep);
  EXPECT_EQ(piece_hulls(corner->apply(box_region(kSquare, {{0, 5}, {0, 5}}))),
            (std::vector<Box>{{{5, 5}, {5, 5}}}));
  // Across the seam: headings [0, 10] kept by a polygon on [340, 360] leave heading 0.
  const auto left =
      poly(kMotion, {"speed", "heading"}, {{0, 340}, {3, 340}, {3, 360}, {0, 360}}, Mode::keep);
  EXPECT_EQ(piece_hulls(left->apply(box_region(kMotion, {{0, 3}, {0, 10}}))),
            (std::vector<Box>{{{0, 3}, {0, 0}}}));
}

TEST(PolygonCases, Clearance) {
  const Domain& d = *kMotion;
  const auto r = poly(kMotion, {"speed", "heading"}, kHexagon, Mode::forbid);
  EXPECT_NEAR(r->clearance(d, {0.0, 45}), 0.5 / 3, 1e-15);  // to the vertex (0.5, 45)
  EXPECT_EQ(r->clearance(d, {1.5, 45}), 0.0);               // inside R
  // Kept headings -10 .. 10: from heading 0 the nearest boundary is 10 degrees away, across
  // neither the seam nor the band's cut there.
  const auto k =
      poly(kMotion, {"heading", "speed"}, {{-10, 0}, {10, 0}, {10, 3}, {-10, 3}}, Mode::keep);
  EXPECT_NEAR(k->clearance(d, {1.5, 0}), 10.0 / 360, 1e-15);
  EXPECT_NEAR(k->clearance(d, {1.5, 355}), 5.0 / 360, 1e-15);
  EXPECT_NEAR(k->clearance(d, {0.1, 2}), 8.0 / 360, 1e-15);
  EXPECT_NEAR(k->clearance(d, {0.01, 2}), 0.01 / 3, 1e-15);
  EXPECT_EQ(k->clearance(d, {1.5, 180}), 0.0);
}

TEST(PolygonCases, RejectedInput) {
  auto field_of = [](auto&& make) {
    try {
      make();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  const std::array<std::string, 2> sh{"speed", "heading"};
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, 1}, {2, 2}}, Mode::keep);
            }),
            "polygon.points");  // zero area
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, 1}, {1, 0}, {0, 1}}, Mode::keep);
            }),
            "polygon.points");  // self-intersecting (a bow tie)
  EXPECT_EQ(field_of([&] { poly(kMotion, sh, {{0, 0}, {1, 1}}, Mode::keep); }), "polygon.points");
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, std::nan("")}, {1, 0}}, Mode::keep);
            }),
            "polygon.points[1]");
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, 0}, {1, 0}, {0, 1}}, Mode::keep);
            }),
            "polygon.points[2]");
  EXPECT_EQ(field_of([&] {
              poly(kMotion, {"speed", "tilt"}, kHexagon, Mode::keep);
            }),
            "polygon.over[1]");
  EXPECT_EQ(field_of([&] {
              poly(kMotion, {"speed", "speed"}, kHexagon, Mode::keep);
            }),
            "polygon.over");
  EXPECT_EQ(
      field_of([&] {
        poly(kMotion, sh, kHexagon, Mode::keep, {{{1.2, 40}, {1.8, 50}, {1.8, 40}, {1.2, 50}}});
      }),
      "polygon.holes[0]");
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, 0}, {1, 1e9}}, Mode::keep);
            }),
            "polygon.points");  // more than 4 turns of the heading
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, -300}, {1, -300}, {1, 1200}}, Mode::keep);
            }),
            "polygon.points");  // 1500 degrees: 4 1/6 turns
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, -300}, {1, -300}, {1, 1140}}, Mode::keep);
            }),
            "no error");  // exactly 4 turns
  // A speed 2^40 widths (3 each) past the range overflows CGAL's double filters; 1e12 does not.
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, 0}, {3 + 0x1p40 * 3 * 1.01, 10}}, Mode::keep);
            }),
            "polygon.points[2]");
  EXPECT_EQ(field_of([&] {
              poly(kMotion, sh, {{0, 0}, {1, 0}, {1e12, 10}}, Mode::keep);
            }),
            "no error");
}

TEST(PolygonCases, SliverThinnerThanRoundingHoldsNoDoublePoint) {
  // A triangle from (-12.4375, 5.8e-275) to two points 7.7e-304 apart (a fuzzing finding): at
  // x in [-11.875, -11.125] it is about 1e-578 thick, so no double point lies in it. The region
  // is not empty (exact), but sample() and nearest() find no point rather than one outside.
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"x", -12, -11, false}, {"y", 0, 10, false}});
  const auto sliver =
      poly(d, {"x", "y"},
           {{-12.4375, 5.7878714351305954e-275}, {7.7468171457786723e-304, 0}, {0, 0}}, Mode::keep);
  const RegionPtr r = sliver->apply(box_region(d, {{-11.875, -11.125}, {0, 10}}));
  ASSERT_FALSE(r->empty());
  intervote::Rng rng(3);
  for (int k = 0; k < 20; ++k)
    EXPECT_FALSE(r->sample(rng));
  EXPECT_FALSE(r->nearest({-11.5, 5}));
  EXPECT_FALSE(r->nearest({-11.5, 0}));
}

TEST(PolygonCases, SubnormalVertexIsRefused) {
  // A fuzzing finding: a triangle with a vertex at the smallest subnormal, forbidden on a box
  // through the seam after a kept rectangle, crashed inside CGAL (its segment intersection read
  // an empty result: the filters fail on 1 and 2 ulps of 0; 3 ulps and 1e-320 passed). Refused.
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", 0, 10, false}, {"c1", 0, 16, true}});
  try {
    poly(d, {"c0", "c1"}, {{-5, 4.9406564584124654e-324}, {-4.375, 0}, {0, 0}}, Mode::forbid);
    ADD_FAILURE() << "a subnormal vertex was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "polygon.points[0]");
  }
  // A tiny normal coordinate is kept, and decided exactly.
  const auto keep = poly(d, {"c0", "c1"}, {{2.5, -4}, {7.5, -4}, {7.5, 20}, {2.5, 20}}, Mode::keep);
  const auto forbid = poly(d, {"c0", "c1"}, {{-5, 1e-300}, {-4.375, 0}, {0, 0}}, Mode::forbid);
  const RegionPtr r = forbid->apply(keep->apply(box_region(d, {{0, 10}, {12, 4}})));
  EXPECT_TRUE(r->contains({5, 14}));
  EXPECT_TRUE(r->contains({5, 2}));
  EXPECT_FALSE(r->contains({1, 2}));
}

TEST(PolygonCases, HairlineRingSamplesInsideOrNothing) {
  // A fuzzing finding: a hole one hair (about 6e-304) short of its outer ring leaves a sliver
  // whose edges are shorter than rounding; nearest() projected onto one with 0/0 and handed NaN
  // to GMP, which aborts. Points from sample() and nearest() are in the region, or there are none.
  // (The finding's second component was circular, of width 1: that polygon now spans too many
  // periods, so here it is linear.)
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", 0, 10, false}, {"c1", -17, 1, false}});
  const auto k =
      poly(d, {"c0", "c1"}, {{2.5, -16.4375}, {3.75, -15.625}, {7.5, 1.0938463305820285e-303}},
           Mode::keep, {{{2.5, -16.4375}, {3.75, -15.625}, {7.5, 1.7227411842106156e-303}}});
  const RegionPtr r = k->apply(box_region(d, {{0, 10}, {-17, 1}}));
  ASSERT_FALSE(r->empty());
  intervote::Rng rng(5);
  for (int n = 0; n < 20; ++n) {
    if (const auto x = r->sample(rng)) {
      EXPECT_TRUE(r->contains(*x));
    }
  }
  for (const Point& x : {Point{5, -15.5}, Point{0, -16}, Point{7.5, 1e-303}}) {
    if (const auto p = r->nearest(x)) {
      EXPECT_TRUE(r->contains(*p));
    }
  }
  EXPECT_FALSE(r->contains({std::nan(""), -15.5}));
}

}  // namespace
