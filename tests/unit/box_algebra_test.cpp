// Boxes, box regions and box restrictions (docs/design.md §3.1–3.3): Table 1 on a one-component
// domain through BoxRegion/BoxRestriction, n-D peeling in component order, restrictions naming only
// some components, pieces versus cells, arcs in boxes.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "intervote/error.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "test_support.hpp"

namespace {

using intervote::Box;
using intervote::BoxRegion;
using intervote::BoxRestriction;
using intervote::Component;
using intervote::Domain;
using intervote::InputError;
using intervote::Interval;
using intervote::Point;
using intervote::RegionPtr;
using ivtest::sorted;
using Boxes = intervote::BoxList;
using Mode = BoxRestriction::Mode;

std::shared_ptr<const Domain> domain(std::vector<Component> cs) {
  return std::make_shared<const Domain>(std::move(cs));
}

const auto kLine = domain({{"x", 0, 10, false}});
const auto kCircle = domain({{"heading", 0, 360, true}});
const auto kSquare = domain({{"x", 0, 10, false}, {"y", 0, 10, false}});
const auto kCube = domain({{"x", 0, 10, false}, {"y", 0, 10, false}, {"z", 0, 10, false}});
const auto kMotion = domain({{"speed", 0, 3, false}, {"heading", 0, 360, true}});

// Applies "forbid `v` on x" to the one-component alternative `a`.
Boxes forbid_1d(Interval a, Interval v) {
  auto r = BoxRestriction::from_bounds(kLine, {{"x", v}}, Mode::forbid);
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kLine, Box{a}));
  return sorted(std::static_pointer_cast<const BoxRegion>(out)->boxes());
}

Boxes boxes_of(const RegionPtr& r) {
  return sorted(std::dynamic_pointer_cast<const BoxRegion>(r)->boxes());
}

// ---- Table 1 through BoxRestriction on a one-component domain --------------------------------

TEST(Table1Region, EveryRowOfTheTable) {
  const Interval a{2, 8};
  EXPECT_EQ(forbid_1d(a, {0, 1}), (Boxes{{{2, 8}}}));            // left of a
  EXPECT_EQ(forbid_1d(a, {9, 10}), (Boxes{{{2, 8}}}));           // right of a
  EXPECT_EQ(forbid_1d(a, {5, 9}), (Boxes{{{2, 5}}}));            // covers the right end
  EXPECT_EQ(forbid_1d(a, {1, 5}), (Boxes{{{5, 8}}}));            // covers the left end
  EXPECT_TRUE(forbid_1d(a, {1, 9}).empty());                     // covers a
  EXPECT_EQ(forbid_1d(a, {4, 6}), (Boxes{{{2, 4}}, {{6, 8}}}));  // strictly inside: split
  EXPECT_EQ(forbid_1d(a, {-5, 5}), (Boxes{{{5, 8}}}));           // reaching past the domain
}

TEST(Table1Region, DiscreteCases) {
  EXPECT_TRUE(forbid_1d({3, 3}, {3, 5}).empty());
  EXPECT_EQ(forbid_1d({1, 3}, {3, 5}), (Boxes{{{1, 3}}}));
}

TEST(Table1Region, SplitGivesTwoPieces) {
  auto r = BoxRestriction::from_bounds(kLine, {{"x", {4, 6}}}, Mode::forbid);
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kLine, Box{{2, 8}}));
  const auto pieces = out->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0]->hull(), (Box{{2, 4}}));  // canonical order: by lower bound
  EXPECT_EQ(pieces[1]->hull(), (Box{{6, 8}}));
  EXPECT_DOUBLE_EQ(out->measure(), 4.0);
}

TEST(Table1Region, KeepIsTheIntersection) {
  auto k = BoxRestriction::from_bounds(kLine, {{"x", {5, 20}}}, Mode::keep);
  EXPECT_EQ(boxes_of(k->apply(std::make_shared<BoxRegion>(kLine, Box{{2, 8}}))), (Boxes{{{5, 8}}}));
  EXPECT_TRUE(k->apply(std::make_shared<BoxRegion>(kLine, Box{{1, 4}}))->empty());
}

TEST(Table1Region, WholeCircleMinusAnArc) {
  auto r = BoxRestriction::from_bounds(kCircle, {{"heading", {40, 80}}}, Mode::forbid);
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kCircle, Box{{0, 360}}));
  EXPECT_EQ(boxes_of(out), (Boxes{{{80, 40}}}));  // [80, 40]: stored as printed
  EXPECT_EQ(out->pieces().size(), 1u);            // one arc through the seam, not two
  EXPECT_DOUBLE_EQ(out->measure(), 320.0);
  EXPECT_TRUE(out->contains({0}));
  EXPECT_TRUE(out->contains({40}));
  EXPECT_FALSE(out->contains({60}));
}

TEST(Table1Region, ArcRestrictionWrittenThroughTheSeam) {
  // [350, 10] written by the user; the arc [300, 60] loses its middle.
  auto r = BoxRestriction::from_bounds(kCircle, {{"heading", {350, 10}}}, Mode::forbid);
  EXPECT_EQ(r->box(), (Box{{350, 10}}));
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kCircle, Box{{300, 60}}));
  EXPECT_EQ(boxes_of(out), (Boxes{{{10, 60}}, {{300, 350}}}));
  const auto pieces = out->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0]->hull(), (Box{{10, 60}}));
  EXPECT_EQ(pieces[1]->hull(), (Box{{300, 350}}));
}

// ---- n-D peeling --------------------------------------------------------------------------------

TEST(Peel, SquareMinusCentreGivesFourBoxesInComponentOrder) {
  Boxes out;
  intervote::subtract(*kSquare, {{0, 10}, {0, 10}}, {{4, 6}, {4, 6}}, out);
  // Along x first: the parts left and right of the slab; then, inside x's slab [4,6], the parts
  // below and above along y.
  const Boxes expected{{{0, 4}, {0, 10}}, {{6, 10}, {0, 10}}, {{4, 6}, {0, 4}}, {{4, 6}, {6, 10}}};
  EXPECT_EQ(sorted(out), sorted(expected));
  EXPECT_EQ(out, expected);  // and in peeling order
}

TEST(Peel, RingIsOnePieceOfFourCells) {
  auto r = BoxRestriction::from_bounds(kSquare, {{"x", {4, 6}}, {"y", {4, 6}}}, Mode::forbid);
  RegionPtr ring = r->apply(std::make_shared<BoxRegion>(kSquare, Box{{0, 10}, {0, 10}}));
  EXPECT_EQ(ring->size(), 4u);
  EXPECT_EQ(ring->cells().size(), 4u);
  ASSERT_EQ(ring->pieces().size(), 1u);
  EXPECT_EQ(ring->pieces()[0]->size(), 4u);
  EXPECT_EQ(ring->hull(), (Box{{0, 10}, {0, 10}}));
  EXPECT_DOUBLE_EQ(ring->measure(), 100.0 - 4.0);
  EXPECT_FALSE(ring->contains({5, 5}));
  EXPECT_TRUE(ring->contains({5, 4}));  // the hole's boundary belongs to the closure
  EXPECT_TRUE(ring->contains({1, 9}));
  // cells() in canonical order: lower bounds lexicographically.
  const auto cells = ring->cells();
  EXPECT_EQ(cells[0]->hull(), (Box{{0, 4}, {0, 10}}));
  EXPECT_EQ(cells[1]->hull(), (Box{{4, 6}, {0, 4}}));
  EXPECT_EQ(cells[2]->hull(), (Box{{4, 6}, {6, 10}}));
  EXPECT_EQ(cells[3]->hull(), (Box{{6, 10}, {0, 10}}));
}

TEST(Peel, ThreeDimensions) {
  Boxes out;
  intervote::subtract(*kCube, {{0, 10}, {0, 10}, {0, 10}}, {{2, 4}, {3, 5}, {6, 8}}, out);
  const Boxes expected{
      {{0, 2}, {0, 10}, {0, 10}}, {{4, 10}, {0, 10}, {0, 10}},  // outside along x
      {{2, 4}, {0, 3}, {0, 10}},  {{2, 4}, {5, 10}, {0, 10}},   // in x's slab, outside along y
      {{2, 4}, {3, 5}, {0, 6}},   {{2, 4}, {3, 5}, {8, 10}},    // in both slabs, along z
  };
  EXPECT_EQ(out, expected);
  double v = 0;
  for (const Box& b : out)
    v += intervote::volume(*kCube, b);
  EXPECT_DOUBLE_EQ(v, 1000.0 - 2 * 2 * 2);
}

TEST(Peel, AtMostTwoNBoxes) {
  Boxes out;
  intervote::subtract(*kCube, {{0, 10}, {0, 10}, {0, 10}}, {{1, 9}, {1, 9}, {1, 9}}, out);
  EXPECT_EQ(out.size(), 6u);
}

TEST(Peel, RestrictionNamingSomeComponentsLeavesTheOthersUnrestricted) {
  auto r = BoxRestriction::from_bounds(kCube, {{"y", {3, 5}}}, Mode::forbid);
  EXPECT_EQ(r->box(), (Box{{0, 10}, {3, 5}, {0, 10}}));
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kCube, Box{{1, 2}, {0, 10}, {4, 7}}));
  EXPECT_EQ(boxes_of(out), (Boxes{{{1, 2}, {0, 3}, {4, 7}}, {{1, 2}, {5, 10}, {4, 7}}}));
  auto k = BoxRestriction::from_bounds(kCube, {{"z", {5, 6}}}, Mode::keep);
  EXPECT_EQ(boxes_of(k->apply(std::make_shared<BoxRegion>(kCube, Box{{1, 2}, {0, 10}, {4, 7}}))),
            (Boxes{{{1, 2}, {0, 10}, {5, 6}}}));
}

TEST(Peel, BoxMissingTheRestrictionIsKeptWhole) {
  Boxes out;
  intervote::subtract(*kSquare, {{0, 3}, {0, 3}}, {{4, 6}, {0, 10}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 3}, {0, 3}}}));
}

TEST(Peel, TouchingOnlyAFaceRemovesNothing) {
  // cl(A \ R) = A when R meets A only on a face: A itself, with no lower-dimensional leftovers.
  Boxes out;
  intervote::subtract(*kSquare, {{0, 4}, {0, 10}}, {{4, 6}, {0, 10}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 4}, {0, 10}}}));
  out.clear();
  intervote::subtract(*kSquare, {{0, 4}, {0, 10}}, {{4, 6}, {2, 3}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 4}, {0, 10}}}));
  out.clear();
  intervote::subtract(*kMotion, {{0, 3}, {20, 40}}, {{0, 3}, {40, 80}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 3}, {20, 40}}}));
}

TEST(Peel, DiscreteComponentOnTheForbiddenFace) {
  // cl({3} x [0,10] \ [3,5] x [4,6]) = {3} x ([0,4] ∪ [6,10]).
  Boxes out;
  intervote::subtract(*kSquare, {{3, 3}, {0, 10}}, {{3, 5}, {4, 6}}, out);
  EXPECT_EQ(sorted(out), (Boxes{{{3, 3}, {0, 4}}, {{3, 3}, {6, 10}}}));
}

TEST(Peel, ForbiddenSegmentInsideASquareRemovesNothing) {
  Boxes out;
  intervote::subtract(*kSquare, {{0, 10}, {0, 10}}, {{4, 6}, {5, 5}}, out);
  double v = 0;
  for (const Box& b : out)
    v += intervote::volume(*kSquare, b);
  EXPECT_DOUBLE_EQ(v, 100.0);
  EXPECT_TRUE(BoxRegion(kSquare, out).contains({5, 5}));
}

TEST(Peel, CircularComponent) {
  // Forbid speed [1,2] x heading [350,10] on the whole motion domain.
  auto r = BoxRestriction::from_bounds(kMotion, {{"speed", {1, 2}}, {"heading", {350, 10}}},
                                       Mode::forbid);
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kMotion, intervote::whole(*kMotion)));
  EXPECT_EQ(boxes_of(out), (Boxes{{{0, 1}, {0, 360}}, {{1, 2}, {10, 350}}, {{2, 3}, {0, 360}}}));
  EXPECT_DOUBLE_EQ(out->measure(), 3 * 360.0 - 1 * 20.0);
  EXPECT_EQ(out->pieces().size(), 1u);
  EXPECT_FALSE(out->contains({1.5, 0}));
  EXPECT_FALSE(out->contains({1.5, 355}));
  EXPECT_TRUE(out->contains({1.5, 10}));
  EXPECT_TRUE(out->contains({0.5, 0}));
}

TEST(Peel, HeadingStripForbiddenAtAllSpeeds) {
  auto r = BoxRestriction::from_bounds(kMotion, {{"heading", {40, 80}}}, Mode::forbid);
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kMotion, Box{{1, 3}, {0, 360}}));
  EXPECT_EQ(boxes_of(out), (Boxes{{{1, 3}, {80, 40}}}));
  EXPECT_EQ(out->hull()[1], (Interval{80, 40}));
  EXPECT_DOUBLE_EQ(out->measure(), 2 * 320.0);
}

TEST(Peel, ForbidMissingTheBoxOnItsSecondComponentLeavesExactlyTheOneBox) {
  // R meets A along x ([4,6] inside [0,10]) but not along y ([5,8] is above [0,3]): A \ R = A.
  // Peeling along x first would cut A into three slabs; A comes back as the one box it was.
  Boxes out;
  intervote::subtract(*kSquare, {{0, 10}, {0, 3}}, {{4, 6}, {5, 8}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 10}, {0, 3}}}));
  // The same on a circle: heading [20, 340] misses [350, 10].
  out.clear();
  intervote::subtract(*kMotion, {{0, 3}, {350, 10}}, {{1, 2}, {20, 340}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 3}, {350, 10}}}));
  // ... and [10, 20] only touches it at 10.
  out.clear();
  intervote::subtract(*kMotion, {{0, 3}, {350, 10}}, {{1, 2}, {10, 20}}, out);
  EXPECT_EQ(out, (Boxes{{{0, 3}, {350, 10}}}));
  // Through a region: exactly one box, the region itself.
  auto r = BoxRestriction::from_bounds(kSquare, {{"x", {4, 6}}, {"y", {5, 8}}}, Mode::forbid);
  const RegionPtr region = std::make_shared<BoxRegion>(kSquare, Box{{0, 10}, {0, 3}});
  const RegionPtr after = r->apply(region);
  EXPECT_EQ(boxes_of(after), (Boxes{{{0, 10}, {0, 3}}}));
  EXPECT_EQ(after.get(), region.get());
}

// ---- cuts and inside ----------------------------------------------------------------------------

TEST(Cuts, LinearCases) {
  using intervote::cuts;
  const Box a{{0, 10}, {0, 10}};
  EXPECT_TRUE(cuts(*kSquare, a, {{4, 6}, {4, 6}}));                    // a hole in the middle
  EXPECT_TRUE(cuts(*kSquare, a, {{-5, 15}, {-5, 15}}));                // covers a
  EXPECT_TRUE(cuts(*kSquare, a, {{8, 12}, {0, 10}}));                  // covers an end
  EXPECT_FALSE(cuts(*kSquare, {{0, 3}, {0, 3}}, {{4, 6}, {0, 10}}));   // misses along x
  EXPECT_FALSE(cuts(*kSquare, {{0, 10}, {0, 3}}, {{4, 6}, {5, 8}}));   // misses along y
  EXPECT_FALSE(cuts(*kSquare, {{0, 4}, {0, 10}}, {{4, 6}, {0, 10}}));  // touches a face
  EXPECT_FALSE(cuts(*kSquare, a, {{4, 6}, {5, 5}}));  // a segment inside a square: closure
  // A discrete component hit by R is removed there: R does change a.
  EXPECT_TRUE(cuts(*kSquare, {{3, 3}, {0, 10}}, {{3, 5}, {4, 6}}));
  EXPECT_FALSE(cuts(*kSquare, {{3, 3}, {0, 10}}, {{3.5, 5}, {4, 6}}));
}

TEST(Cuts, ArcsAcrossTheSeam) {
  using intervote::cuts;
  const Box a{{0, 3}, {350, 10}};
  EXPECT_TRUE(cuts(*kMotion, a, {{0, 3}, {0, 5}}));       // after the seam
  EXPECT_TRUE(cuts(*kMotion, a, {{0, 3}, {340, 355}}));   // before it
  EXPECT_TRUE(cuts(*kMotion, a, {{0, 3}, {355, 5}}));     // both through it
  EXPECT_TRUE(cuts(*kMotion, a, {{1, 2}, {0, 360}}));     // every heading
  EXPECT_FALSE(cuts(*kMotion, a, {{0, 3}, {20, 340}}));   // misses
  EXPECT_FALSE(cuts(*kMotion, a, {{0, 3}, {10, 20}}));    // touches at 10
  EXPECT_FALSE(cuts(*kMotion, a, {{0, 3}, {340, 350}}));  // touches at 350
  EXPECT_FALSE(cuts(*kMotion, a, {{0, 3}, {10, 350}}));   // the complement: touches both ends
  EXPECT_FALSE(cuts(*kMotion, a, {{0, 3}, {0, 0}}));      // a point inside the arc: closure
  // [300, 60] and [30, 330] meet twice.
  EXPECT_TRUE(cuts(*kMotion, {{0, 3}, {300, 60}}, {{0, 3}, {30, 330}}));
  // The whole circle is cut by any arc of positive width, not by a point.
  EXPECT_TRUE(cuts(*kMotion, {{0, 3}, {0, 360}}, {{0, 3}, {40, 80}}));
  EXPECT_FALSE(cuts(*kMotion, {{0, 3}, {0, 360}}, {{0, 3}, {40, 40}}));
  // A heading strip at speeds the box does not have.
  EXPECT_FALSE(cuts(*kMotion, a, {{3, 3}, {0, 5}}));
}

TEST(Inside, LinearCases) {
  using intervote::inside;
  const Box a{{1, 2}, {1, 2}};
  EXPECT_TRUE(inside(*kSquare, a, {{0, 5}, {0, 5}}));
  EXPECT_TRUE(inside(*kSquare, a, a));
  EXPECT_TRUE(inside(*kSquare, a, {{1, 2}, {-5, 50}}));  // sharing faces, reaching past the domain
  EXPECT_FALSE(inside(*kSquare, a, {{0, 1.5}, {0, 5}}));
  EXPECT_FALSE(inside(*kSquare, a, {{0, 5}, {3, 5}}));
  EXPECT_TRUE(inside(*kSquare, {{3, 3}, {1, 2}}, {{3, 5}, {0, 5}}));  // a point on k's face
}

TEST(Inside, ArcsAcrossTheSeam) {
  using intervote::inside;
  const Box a{{0, 3}, {350, 10}};
  EXPECT_TRUE(inside(*kMotion, a, {{0, 3}, {340, 20}}));
  EXPECT_TRUE(inside(*kMotion, a, {{0, 3}, {350, 10}}));
  EXPECT_TRUE(inside(*kMotion, a, {{0, 3}, {0, 360}}));
  EXPECT_TRUE(inside(*kMotion, a, {{0, 3}, {300, 200}}));   // the long way round
  EXPECT_FALSE(inside(*kMotion, a, {{0, 3}, {0, 20}}));     // misses 350..360
  EXPECT_FALSE(inside(*kMotion, a, {{0, 3}, {340, 360}}));  // misses 0..10
  EXPECT_FALSE(inside(*kMotion, a, {{0, 3}, {10, 350}}));   // the complement
  EXPECT_FALSE(inside(*kMotion, a, {{1, 3}, {340, 20}}));   // speed sticks out
  EXPECT_FALSE(inside(*kMotion, {{0, 3}, {0, 360}}, {{0, 3}, {10, 0}}));
  EXPECT_TRUE(inside(*kMotion, {{0, 3}, {0, 360}}, {{0, 3}, {0, 360}}));
  EXPECT_TRUE(inside(*kMotion, {{0, 3}, {355, 355}}, {{0, 3}, {350, 10}}));
  // An arc that ends at the seam, written with hi = max or hi = min: the same set.
  EXPECT_TRUE(inside(*kMotion, {{0, 3}, {350, 360}}, {{0, 3}, {300, 0}}));
  EXPECT_TRUE(inside(*kMotion, {{0, 3}, {350, 0}}, {{0, 3}, {300, 360}}));
  EXPECT_TRUE(inside(*kMotion, {{0, 3}, {350, 0}}, {{0, 3}, {350, 0}}));
}

TEST(SameRegion, KeepAndForbidThatChangeNothingReturnTheRegionItself) {
  const RegionPtr region = std::make_shared<BoxRegion>(kMotion, Box{{1, 2}, {350, 10}});
  auto apply = [&](const std::vector<std::pair<std::string, Interval>>& bounds, Mode mode) {
    return BoxRestriction::from_bounds(kMotion, bounds, mode)->apply(region);
  };
  EXPECT_EQ(apply({{"heading", {340, 20}}}, Mode::keep).get(), region.get());
  EXPECT_EQ(apply({{"speed", {0, 2}}}, Mode::keep).get(), region.get());
  EXPECT_EQ(apply({{"heading", {20, 340}}}, Mode::forbid).get(), region.get());
  EXPECT_EQ(apply({{"speed", {2, 3}}, {"heading", {0, 5}}}, Mode::forbid).get(), region.get());
  // When something changes, a new region.
  const RegionPtr kept = apply({{"heading", {0, 20}}}, Mode::keep);
  EXPECT_NE(kept.get(), region.get());
  EXPECT_EQ(boxes_of(kept), (Boxes{{{1, 2}, {0, 10}}}));
  const RegionPtr cut = apply({{"heading", {0, 5}}}, Mode::forbid);
  EXPECT_NE(cut.get(), region.get());
  EXPECT_EQ(boxes_of(cut), (Boxes{{{1, 2}, {5, 10}}, {{1, 2}, {350, 360}}}));
  // An arc ending at the seam written with hi = min is inside [300, 360] all the same.
  const RegionPtr seam = std::make_shared<BoxRegion>(kMotion, Box{{1, 2}, {350, 0}});
  EXPECT_EQ(BoxRestriction(kMotion, Box{{0, 3}, {300, 360}}, Mode::keep).apply(seam).get(),
            seam.get());
}

TEST(SameRegion, ForbidLeavesTheBoxesItMissesAsTheyWere) {
  // The ring minus a strip that crosses only its left column: the other three cells untouched.
  const RegionPtr ring = std::make_shared<BoxRegion>(
      kSquare, Boxes{{{0, 4}, {0, 10}}, {{6, 10}, {0, 10}}, {{4, 6}, {0, 4}}, {{4, 6}, {6, 10}}});
  auto r = BoxRestriction::from_bounds(kSquare, {{"x", {1, 2}}, {"y", {-1, 11}}}, Mode::forbid);
  const RegionPtr out = r->apply(ring);
  EXPECT_NE(out.get(), ring.get());
  EXPECT_EQ(boxes_of(out), (Boxes{{{0, 1}, {0, 10}},
                                  {{2, 4}, {0, 10}},
                                  {{4, 6}, {0, 4}},
                                  {{4, 6}, {6, 10}},
                                  {{6, 10}, {0, 10}}}));
  // A box inside the hole cuts none of them: the ring itself.
  auto hole =
      BoxRestriction::from_bounds(kSquare, {{"x", {4.5, 5.5}}, {"y", {4.5, 5.5}}}, Mode::forbid);
  EXPECT_EQ(hole->apply(ring).get(), ring.get());
}

// ---- keep, intersection, pieces on arcs ---------------------------------------------------------

TEST(Keep, ArcsMeetingTwiceGiveTwoPieces) {
  auto k = BoxRestriction::from_bounds(kMotion, {{"heading", {30, 330}}}, Mode::keep);
  RegionPtr out = k->apply(std::make_shared<BoxRegion>(kMotion, Box{{0, 3}, {300, 60}}));
  EXPECT_EQ(boxes_of(out), (Boxes{{{0, 3}, {30, 60}}, {{0, 3}, {300, 330}}}));
  const auto pieces = out->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0]->hull(), (Box{{0, 3}, {30, 60}}));
  EXPECT_EQ(pieces[1]->hull(), (Box{{0, 3}, {300, 330}}));
  // The two pieces' hull is the shorter arc covering both: [300, 60].
  EXPECT_EQ(out->hull(), (Box{{0, 3}, {300, 60}}));
}

TEST(Keep, ReachingPastTheDomain) {
  Boxes out;
  intervote::intersect(*kSquare, {{0, 10}, {0, 10}}, {{2, 5}, {-5, 50}}, out);
  EXPECT_EQ(out, (Boxes{{{2, 5}, {0, 10}}}));
}

// Found by fuzz_box_algebra: two boxes sharing the face x = 4, sliced there by a kept segment,
// both gave that face ({4} x [0, 5] twice, overlapping).
TEST(Keep, SliceAtASharedFaceIsGivenOnce) {
  BoxRegion r(kSquare, Boxes{{{0, 4}, {0, 5}}, {{4, 10}, {0, 5}}});
  RegionPtr out = r.keep({{4, 4}, {0, 10}});
  EXPECT_EQ(boxes_of(out), (Boxes{{{4, 4}, {0, 5}}}));
  // Offset faces: the second box adds only what the first does not hold.
  BoxRegion offset(kSquare, Boxes{{{0, 4}, {0, 5}}, {{4, 10}, {2, 8}}});
  EXPECT_EQ(boxes_of(offset.keep({{4, 4}, {0, 10}})), (Boxes{{{4, 4}, {0, 5}}, {{4, 4}, {5, 8}}}));
  // A kept box touching the first box only at its face: the face is inside the second box.
  EXPECT_EQ(boxes_of(r.keep({{4, 6}, {0, 10}})), (Boxes{{{4, 6}, {0, 5}}}));
  // On a circle: the face at the seam (360 and 0 are one point).
  BoxRegion seam(kMotion, Boxes{{{0, 3}, {300, 360}}, {{0, 3}, {0, 20}}});
  EXPECT_EQ(boxes_of(seam.keep({{0, 3}, {0, 0}})), (Boxes{{{0, 3}, {0, 0}}}));
}

TEST(Pieces, BoxesMeetingAtTheSeamAreOnePiece) {
  BoxRegion r(kCircle, Boxes{{{350, 360}}, {{0, 10}}});
  ASSERT_EQ(r.pieces().size(), 1u);
  EXPECT_EQ(r.hull(), (Box{{350, 10}}));
  EXPECT_EQ(r.cells().size(), 2u);
}

TEST(Pieces, StripSplitsTheSquareInTwo) {
  auto r = BoxRestriction::from_bounds(kSquare, {{"x", {4, 6}}}, Mode::forbid);
  RegionPtr out = r->apply(std::make_shared<BoxRegion>(kSquare, Box{{0, 10}, {0, 10}}));
  const auto pieces = out->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0]->hull(), (Box{{0, 4}, {0, 10}}));
  EXPECT_EQ(pieces[1]->hull(), (Box{{6, 10}, {0, 10}}));
}

TEST(Pieces, CornerContactConnects) {
  BoxRegion r(kSquare, Boxes{{{0, 1}, {0, 1}}, {{1, 2}, {1, 2}}});
  EXPECT_EQ(r.pieces().size(), 1u);
  BoxRegion apart(kSquare, Boxes{{{0, 1}, {0, 1}}, {{1.5, 2}, {1, 2}}});
  EXPECT_EQ(apart.pieces().size(), 2u);
}

// ---- admits, checks, box helpers ----------------------------------------------------------------

TEST(Admits, ForbidExcludesOnlyTheInterior) {
  auto r = BoxRestriction::from_bounds(kMotion, {{"speed", {1, 2}}, {"heading", {350, 10}}},
                                       Mode::forbid);
  EXPECT_FALSE(r->admits({1.5, 0}));
  EXPECT_FALSE(r->admits({1.5, 355}));
  EXPECT_FALSE(r->admits({1.5, 5}));
  EXPECT_TRUE(r->admits({1.5, 10}));   // boundary
  EXPECT_TRUE(r->admits({1.5, 350}));  // boundary
  EXPECT_TRUE(r->admits({1, 0}));      // boundary
  EXPECT_TRUE(r->admits({2.5, 0}));
  EXPECT_TRUE(r->admits({1.5, 180}));
}

TEST(Admits, ForbiddenWholeCircleHasNoBoundaryOnTheCircle) {
  // Speed [1,2] at every heading: the heading component has no boundary, so (1.5, 0) is interior.
  auto r = BoxRestriction::from_bounds(kMotion, {{"speed", {1, 2}}}, Mode::forbid);
  EXPECT_FALSE(r->admits({1.5, 0}));
  EXPECT_FALSE(r->admits({1.5, 360}));
  EXPECT_FALSE(r->admits({1.5, 180}));
  EXPECT_TRUE(r->admits({2, 0}));
}

TEST(Admits, ForbiddenBoundOnTheDomainEdgeIsNoBoundary) {
  // x in [1,2] forbidden for every y: the unnamed linear component, and a bound at or past the
  // domain's edge, are interior too: (1.5, y) with y on the square's edge is not admitted, as
  // BoxRegion removes it (the region agrees below).
  auto r = BoxRestriction::from_bounds(kSquare, {{"x", {1, 2}}}, Mode::forbid);
  EXPECT_FALSE(r->admits({1.5, 0}));
  EXPECT_FALSE(r->admits({1.5, 10}));
  EXPECT_TRUE(r->admits({1, 0}));
  auto past = BoxRestriction::from_bounds(kSquare, {{"x", {-1, 2}}, {"y", {8, 12}}}, Mode::forbid);
  EXPECT_FALSE(past->admits({0, 10}));
  EXPECT_FALSE(past->admits({1, 9}));
  EXPECT_TRUE(past->admits({2, 10}));
  EXPECT_TRUE(past->admits({0, 8}));
  const RegionPtr cut = past->apply(std::make_shared<BoxRegion>(kSquare, Box{{0, 10}, {0, 10}}));
  for (const Point& p : {Point{0, 10}, Point{1, 9}, Point{2, 10}, Point{0, 8}, Point{3, 9}})
    EXPECT_EQ(cut->contains(p), past->admits(p)) << p[0] << ", " << p[1];
}

TEST(Admits, KeepIncludesTheBoundary) {
  auto k = BoxRestriction::from_bounds(kMotion, {{"speed", {0, 2.5}}}, Mode::keep);
  EXPECT_TRUE(k->admits({2.5, 100}));
  EXPECT_TRUE(k->admits({0, 0}));
  EXPECT_FALSE(k->admits({2.6, 100}));
}

TEST(BoxRestriction, BadInputThrows) {
  EXPECT_THROW(BoxRestriction::from_bounds(kSquare, {{"w", {0, 1}}}, Mode::forbid), InputError);
  EXPECT_THROW(BoxRestriction::from_bounds(kSquare, {{"x", {0, 1}}, {"x", {2, 3}}}, Mode::forbid),
               InputError);
  EXPECT_THROW(BoxRestriction::from_bounds(kSquare, {{"x", {3, 1}}}, Mode::forbid), InputError);
  EXPECT_THROW(BoxRestriction::from_bounds(kSquare, {{"x", {std::nan(""), 1}}}, Mode::forbid),
               InputError);
  EXPECT_THROW(BoxRestriction(kSquare, Box{{3, 1}, {0, 10}}, Mode::keep), InputError);
  EXPECT_THROW(BoxRestriction(kSquare, Box{{0, 1}}, Mode::keep), InputError);
  EXPECT_THROW(BoxRestriction(kCircle, Box{{360, 10}}, Mode::keep), InputError);  // lo = max
  EXPECT_THROW(BoxRestriction(kCircle, Box{{10, 380}}, Mode::keep), InputError);  // hi > max
  EXPECT_THROW(BoxRestriction(kCircle, Box{{350, 370}}, Mode::keep),
               InputError);  // the old unrolled form
  EXPECT_THROW(BoxRestriction(kCircle, Box{{-10, 10}}, Mode::keep), InputError);  // lo < min
  EXPECT_NO_THROW(BoxRestriction(kCircle, Box{{350, 10}}, Mode::keep));  // through the seam
}

TEST(BoxHelpers, VolumeDimensionMidpointNearest) {
  EXPECT_DOUBLE_EQ(intervote::volume(*kSquare, {{0, 2}, {1, 4}}), 6.0);
  EXPECT_DOUBLE_EQ(intervote::volume(*kSquare, {{0, 2}, {1, 1}}), 0.0);
  // Along the arc: [1,2] x [350,10] is 1 x 20; [0,3] x the whole circle is 3 x 360.
  EXPECT_DOUBLE_EQ(intervote::volume(*kMotion, {{1, 2}, {350, 10}}), 20.0);
  EXPECT_DOUBLE_EQ(intervote::volume(*kMotion, {{0, 3}, {0, 360}}), 1080.0);
  EXPECT_DOUBLE_EQ(intervote::volume(*kMotion, {{0, 3}, {300, 0}}), 180.0);
  EXPECT_EQ(intervote::dimension({{0, 2}, {1, 1}}), 1u);
  EXPECT_EQ(intervote::midpoint(*kMotion, {{1, 2}, {350, 10}}), (Point{1.5, 0}));
  EXPECT_EQ(intervote::nearest(*kMotion, {{1, 2}, {350, 10}}, {3, 20}), (Point{2, 10}));
  // sqrt((1/3)^2 + (90/360)^2) = sqrt(1/9 + 1/16) = 5/12
  EXPECT_NEAR(intervote::normalized_distance(*kMotion, {0, 350}, {1, 80}), 5.0 / 12.0, 1e-15);
}

TEST(BoxHelpers, CanonicalLess) {
  EXPECT_TRUE(intervote::canonical_less({{0, 4}, {5, 6}}, {{1, 2}, {0, 1}}));
  EXPECT_TRUE(intervote::canonical_less({{1, 2}, {0, 1}}, {{1, 2}, {3, 4}}));
  EXPECT_TRUE(intervote::canonical_less({{1, 2}, {0, 1}}, {{1, 3}, {0, 1}}));  // then by hi
  EXPECT_FALSE(intervote::canonical_less({{1, 2}, {0, 1}}, {{1, 2}, {0, 1}}));
}

TEST(BoxHelpers, CheckBox) {
  // On a circle: lo in [min, max), hi in [min, max]; lo > hi is an arc through the seam.
  EXPECT_NO_THROW(intervote::check_box(*kMotion, {{0, 3}, {350, 10}}, true, "f"));
  EXPECT_NO_THROW(intervote::check_box(*kMotion, {{0, 3}, {300, 0}}, true, "f"));
  EXPECT_NO_THROW(intervote::check_box(*kMotion, {{0, 3}, {300, 360}}, true, "f"));
  EXPECT_NO_THROW(intervote::check_box(*kMotion, {{0, 3}, {0, 360}}, true, "f"));
  EXPECT_NO_THROW(intervote::check_box(*kMotion, {{0, 3}, {0, 0}}, true, "f"));
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}, {350, 370}}, true, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}, {350, 370}}, false, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}, {360, 10}}, false, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}, {-10, 10}}, false, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}, {10, -1}}, false, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}, {std::nan(""), 10}}, false, "f"),
               InputError);
  // On a line: inside the domain when asked, and lo > hi is an error either way.
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 4}, {0, 10}}, true, "f"), InputError);
  EXPECT_NO_THROW(intervote::check_box(*kMotion, {{-1, 4}, {0, 10}}, false, "f"));
  EXPECT_THROW(intervote::check_box(*kMotion, {{2, 1}, {0, 10}}, false, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{2, 1}, {0, 10}}, true, "f"), InputError);
  EXPECT_THROW(intervote::check_box(*kMotion, {{0, 3}}, false, "f"), InputError);  // size
}

TEST(BoxHelpers, CheckBoxNamesTheComponent) {
  try {
    intervote::check_box(*kMotion, {{0, 3}, {350, 370}}, true, "behaviors[1].propose[0]");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "behaviors[1].propose[0].heading");
  }
}

}  // namespace
