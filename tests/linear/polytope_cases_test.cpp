// Hand-computed polytope regions in two and three dimensions: pieces, hulls, measures and
// membership of linear restrictions applied to boxes, on linear components and across a
// circular component's seam.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "intervote/error.hpp"
#include "intervote/linear/linear_restriction.hpp"
#include "intervote/linear/polytope_region.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"

namespace {

using intervote::Box;
using intervote::BoxRegion;
using intervote::Component;
using intervote::Domain;
using intervote::Interval;
using intervote::Point;
using intervote::RegionPtr;
using intervote::Verdict;
using intervote::linear::HalfSpace;
using intervote::linear::LinearRestriction;
using Mode = LinearRestriction::Mode;

std::shared_ptr<const Domain> plane(double xmax = 2, double ymax = 2) {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, xmax, false}, {"y", 0, ymax, false}});
}

RegionPtr apply(const std::shared_ptr<const Domain>& d, const Box& start,
                const std::vector<HalfSpace>& h, Mode mode) {
  const auto r = std::make_shared<LinearRestriction>(d, h, mode);
  return r->apply(std::make_shared<BoxRegion>(d, start));
}

TEST(LinearCases, SquareMinusTriangleIsOnePiece) {
  const auto d = plane();
  // Forbid x + y <= 1: the square keeps x + y >= 1.
  const RegionPtr r = apply(d, {{0, 2}, {0, 2}}, {{{{"x", 1}, {"y", 1}}, 1}}, Mode::forbid);
  EXPECT_EQ(r->kind(), "polytope");
  EXPECT_EQ(r->pieces().size(), 1u);
  EXPECT_EQ(r->hull(), (Box{{0, 2}, {0, 2}}));
  EXPECT_NEAR(r->measure(), 3.5, 1e-12);
  EXPECT_FALSE(r->contains({0.4, 0.4}));
  EXPECT_TRUE(r->contains({0.5, 0.5}));  // on the facet: closed
  EXPECT_TRUE(r->contains({1, 1}));
  EXPECT_TRUE(r->contains({0, 1}));
  EXPECT_FALSE(r->contains({0, 0.999}));
}

TEST(LinearCases, KeptTriangleHasItsHull) {
  const auto d = plane();
  const RegionPtr r = apply(d, {{0, 2}, {0, 2}}, {{{{"x", 1}, {"y", 1}}, 1}}, Mode::keep);
  EXPECT_EQ(r->hull(), (Box{{0, 1}, {0, 1}}));
  EXPECT_NEAR(r->measure(), 0.5, 1e-12);
  EXPECT_TRUE(r->contains({0.5, 0.5}));
  EXPECT_FALSE(r->contains({0.5, 0.51}));
  EXPECT_EQ(r->classify({{0, 0.25}, {0, 0.25}}), Verdict::inside);
  EXPECT_EQ(r->classify({{1.5, 2}, {0, 2}}), Verdict::outside);
  EXPECT_EQ(r->classify({{0, 1}, {0, 1}}), Verdict::boundary);
}

TEST(LinearCases, HullBoundsThatAreNotDoublesRoundOutward) {
  const auto d = plane(1, 1);
  // 3x <= 1 and x + y <= 1: the bound 1/3 is no double, so it stays a facet.
  const RegionPtr r =
      apply(d, {{0, 1}, {0, 1}}, {{{{"x", 3}}, 1}, {{{"x", 1}, {"y", 1}}, 1}}, Mode::keep);
  const Box h = r->hull();
  const double third = 1.0 / 3;  // the double below 1/3
  EXPECT_EQ(h[0].lo, 0);
  EXPECT_EQ(h[0].hi, std::nextafter(third, 1.0));
  EXPECT_EQ(h[1], (Interval{0, 1}));
  EXPECT_TRUE(r->contains({third, 0.5}));
  EXPECT_FALSE(r->contains({std::nextafter(third, 1.0), 0.1}));
  EXPECT_NEAR(r->measure(), 1.0 / 3 - 1.0 / 18, 1e-12);
}

TEST(LinearCases, DiagonalStripSplitsARectangle) {
  const auto d = plane(4, 1);
  // Forbid 1 <= x + y <= 2: left x + y <= 1 (area 0.5), right x + y >= 2 (area 2.5).
  const RegionPtr r = apply(
      d, {{0, 4}, {0, 1}}, {{{{"x", -1}, {"y", -1}}, -1}, {{{"x", 1}, {"y", 1}}, 2}}, Mode::forbid);
  const auto pieces = r->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0]->hull(), (Box{{0, 1}, {0, 1}}));
  EXPECT_EQ(pieces[1]->hull(), (Box{{1, 4}, {0, 1}}));
  EXPECT_NEAR(pieces[0]->measure(), 0.5, 1e-12);
  EXPECT_NEAR(pieces[1]->measure(), 2.5, 1e-12);
  EXPECT_NEAR(r->measure(), 3.0, 1e-12);
}

TEST(LinearCases, BoxEquivalentHalfSpacesAreABoxRestriction) {
  const auto d = plane();
  const auto r = std::make_shared<LinearRestriction>(
      d, std::vector<HalfSpace>{{{{"x", -2}}, -1}, {{{"x", 4}}, 3}, {{{"y", 1}}, 1.5}},
      Mode::forbid);
  ASSERT_NE(r->as_box(), nullptr);
  EXPECT_EQ(r->as_box()->box, (Box{{0.5, 0.75}, {0, 1.5}}));
  EXPECT_EQ(r->as_box()->mode, Mode::forbid);
}

TEST(LinearCases, SimplexInACube) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, 1, false}, {"y", 0, 1, false}, {"z", 0, 1, false}});
  const std::vector<HalfSpace> h{{{{"x", 1}, {"y", 1}, {"z", 1}}, 1}};
  const RegionPtr keep = apply(d, {{0, 1}, {0, 1}, {0, 1}}, h, Mode::keep);
  EXPECT_NEAR(keep->measure(), 1.0 / 6, 1e-12);
  EXPECT_EQ(keep->hull(), (Box{{0, 1}, {0, 1}, {0, 1}}));
  EXPECT_TRUE(keep->contains({0.2, 0.3, 0.5}));
  EXPECT_FALSE(keep->contains({0.2, 0.3, 0.50001}));
  const RegionPtr forbid = apply(d, {{0, 1}, {0, 1}, {0, 1}}, h, Mode::forbid);
  EXPECT_NEAR(forbid->measure(), 5.0 / 6, 1e-12);
  EXPECT_EQ(forbid->pieces().size(), 1u);
  // A slab x + y + z in [1, 2] of the cube: the two corners apart.
  const RegionPtr slab = apply(
      d, {{0, 1}, {0, 1}, {0, 1}},
      {{{{"x", -1}, {"y", -1}, {"z", -1}}, -1}, {{{"x", 1}, {"y", 1}, {"z", 1}}, 2}}, Mode::forbid);
  EXPECT_EQ(slab->pieces().size(), 2u);
  EXPECT_NEAR(slab->measure(), 2.0 / 6, 1e-12);
}

TEST(LinearCases, ThreeComponentsCoupledSpeedTurn) {
  // speed + 0.5 turn <= 2 over speed [0, 3], heading (circular), turn [-1, 1].
  const auto d = std::make_shared<const Domain>(std::vector<Component>{
      {"speed", 0, 3, false}, {"heading", 0, 360, true}, {"turn", -1, 1, false}});
  const RegionPtr r =
      apply(d, {{1, 3}, {350, 10}, {-1, 1}}, {{{{"speed", 1}, {"turn", 0.5}}, 2}}, Mode::keep);
  EXPECT_EQ(r->hull(), (Box{{1, 2.5}, {350, 10}, {-1, 1}}));
  // 20 degrees of heading times the trapezoid over (speed, turn): speed from 1 to 2 - turn / 2,
  // whose length 1 - turn / 2 integrates to 2 over turn in [-1, 1].
  EXPECT_NEAR(r->measure(), 20.0 * 2.0, 1e-9);
  EXPECT_TRUE(r->contains({2.5, 0, -1}));
  EXPECT_FALSE(r->contains({2.5, 0, -0.99}));
}

TEST(LinearCases, SeamPartsTouchAcrossTheSeam) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"h", 0, 360, true}, {"s", 0, 1, false}});
  // h + 10 s >= 3 keeps all of [340, 360] and the part of [0, 20] above the line: they meet
  // at h = 0 (= 360) for s >= 0.3, so one piece.
  const RegionPtr one = apply(d, {{340, 20}, {0, 1}}, {{{{"h", -1}, {"s", -10}}, -3}}, Mode::keep);
  EXPECT_EQ(one->pieces().size(), 1u);
  EXPECT_EQ(one->hull(), (Box{{340, 20}, {0, 1}}));
  EXPECT_TRUE(one->contains({0, 0.5}));
  EXPECT_TRUE(one->contains({359, 0}));
  // h - 5 s >= 5 keeps [340, 360] whole and, of [0, 20], only h >= 5 + 5 s: apart.
  const RegionPtr two = apply(d, {{340, 20}, {0, 1}}, {{{{"h", -1}, {"s", 5}}, -5}}, Mode::keep);
  const auto pieces = two->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0]->hull(), (Box{{5, 20}, {0, 1}}));
  EXPECT_EQ(pieces[1]->hull(), (Box{{340, 360}, {0, 1}}));
  EXPECT_EQ(two->hull(), (Box{{340, 20}, {0, 1}}));
  EXPECT_TRUE(two->contains({0, 0}));  // the seam's point: 360 of [340, 360]
  EXPECT_FALSE(two->contains({1, 0}));
  EXPECT_TRUE(two->contains({5, 0}));
}

TEST(LinearCases, APointOnTheSeamTakesTheReadingOfTheSetsBand) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"h", 0, 360, true}, {"s", 0, 1, false}});
  // h >= 350 puts the set in the band [350, 360]; h - 100 s >= 300 holds at the seam's point
  // read as 360 (not as 0): a point box there is kept, and forbidding the set removes it.
  const std::vector<HalfSpace> h{{{{"h", -1}}, -350}, {{{"h", -1}, {"s", 100}}, -300}};
  EXPECT_FALSE(apply(d, {{0, 0}, {0.5, 0.5}}, h, Mode::keep)->empty());
  EXPECT_TRUE(apply(d, {{0, 0}, {0.5, 0.5}}, h, Mode::forbid)->empty());
  // s = 0.7: 360 - 70 < 300, outside at either reading.
  EXPECT_TRUE(apply(d, {{0, 0}, {0.7, 0.7}}, h, Mode::keep)->empty());
  EXPECT_FALSE(apply(d, {{0, 0}, {0.7, 0.7}}, h, Mode::forbid)->empty());
}

TEST(LinearCases, SampleAndNearestLieInTheRegion) {
  const auto d = plane();
  const RegionPtr r = apply(d, {{0, 2}, {0, 2}}, {{{{"x", 1}, {"y", 3}}, 1}}, Mode::forbid);
  intervote::Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    const auto p = r->sample(rng);
    ASSERT_TRUE(p);
    EXPECT_TRUE(r->contains(*p));
  }
  // The projection of the origin onto x + 3 y >= 1, in normalized distance (both widths 2):
  // (0.1, 0.3).
  const auto n = r->nearest({0, 0});
  ASSERT_TRUE(n);
  EXPECT_TRUE(r->contains(*n));
  EXPECT_NEAR((*n)[0], 0.1, 1e-15);
  EXPECT_NEAR((*n)[1], 0.3, 1e-15);
}

TEST(LinearCases, ChebyshevCentreOfATriangle) {
  const auto d = plane(1, 1);
  const RegionPtr r = apply(d, {{0, 1}, {0, 1}}, {{{{"x", 1}, {"y", 1}}, 1}}, Mode::keep);
  // The right triangle with legs 1: its inscribed circle has radius (2 - sqrt 2) / 2, centred
  // at (r, r).
  const double radius = (2 - std::sqrt(2.0)) / 2;
  const auto c = r->centre();
  ASSERT_TRUE(c);
  EXPECT_NEAR((*c)[0], radius, 1e-12);
  EXPECT_NEAR((*c)[1], radius, 1e-12);
  EXPECT_TRUE(r->contains(*c));
  // Two parts: no single centre.
  const RegionPtr two =
      apply(plane(4, 1), {{0, 4}, {0, 1}},
            {{{{"x", -1}, {"y", -1}}, -1}, {{{"x", 1}, {"y", 1}}, 2}}, Mode::forbid);
  EXPECT_FALSE(two->centre());
}

TEST(LinearCases, ErrorsNameTheField) {
  const auto d = plane();
  auto make = [&](std::vector<HalfSpace> h) {
    return std::make_shared<LinearRestriction>(d, h, Mode::keep, "r");
  };
  auto message = [&](std::vector<HalfSpace> h) {
    try {
      make(std::move(h));
    } catch (const intervote::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{{{"z", 1}}, 1}}).find("r[0].a.z"), std::string::npos);
  EXPECT_NE(message({{{{"x", 0}}, 1}}).find("r[0].a"), std::string::npos);
  EXPECT_NE(message({{{{"x", 1}}, 1}, {{{"y", NAN}}, 1}}).find("r[1].a.y"), std::string::npos);
  EXPECT_NE(message({{{{"x", 1}}, INFINITY}}).find("r[0].le"), std::string::npos);
  EXPECT_NE(message({}).find("r"), std::string::npos);
  EXPECT_NE(message({{{{"x", 1e31}}, 1}}).find("r[0].a.x"), std::string::npos);
  EXPECT_NE(message({{{{"x", 1}, {"y", 1e-31}}, 1}}).find("2^-100"), std::string::npos);
  EXPECT_NE(message({{{{"x", 1}}, 1e61}}).find("r[0].le"), std::string::npos);
}

}  // namespace
