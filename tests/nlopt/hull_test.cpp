// tighten_hull: the true hull lies between the inner and the certified outer hull.

#include <gtest/gtest.h>

#include "intervote/nlopt/hull.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Box;
using intervote::RestrictionPtr;
using intervote::Rng;
using intervote::nlopt::PredicateRestriction;
using intervote::nlopt::tighten_hull;
using Mode = PredicateRestriction::Mode;
using nltest::box;

TEST(TightenHull, DiscBetweenInnerAndOuter) {
  const auto d = nltest::xy(-1, 1);
  const std::vector<RestrictionPtr> rs{
      PredicateRestriction::from_expression(d, "(x - 0.2)^2 + (y + 0.1)^2 <= 0.25", Mode::keep)};
  Rng rng(1);
  const auto h = tighten_hull(*d, box({{-1, 1}, {-1, 1}}), rs, rng);
  ASSERT_TRUE(h.inner);
  EXPECT_FALSE(h.proved_empty);
  // True hull: [-0.3, 0.7] x [-0.6, 0.4].
  const double lo[2] = {-0.3, -0.6}, hi[2] = {0.7, 0.4};
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(h.outer[i].lo, lo[i]);
    EXPECT_GE(h.outer[i].hi, hi[i]);
    EXPECT_GE(h.inner->at(i).lo, lo[i] - 1e-9);
    EXPECT_LE(h.inner->at(i).hi, hi[i] + 1e-9);
    // Both close to the truth.
    EXPECT_GT(h.outer[i].lo, lo[i] - 0.02);
    EXPECT_LT(h.outer[i].hi, hi[i] + 0.02);
    EXPECT_LT(h.inner->at(i).lo, lo[i] + 1e-3);
    EXPECT_GT(h.inner->at(i).hi, hi[i] - 1e-3);
    EXPECT_LE(h.outer[i].lo, h.inner->at(i).lo);
    EXPECT_GE(h.outer[i].hi, h.inner->at(i).hi);
  }
}

TEST(TightenHull, ArcOnACircle) {
  const auto d = nltest::speed_heading();
  // cos(h) > 0.9: h in [0, 25.84] and [334.16, 360), one arc through the seam.
  const std::vector<RestrictionPtr> rs{PredicateRestriction::from_expression(
      d, "cos(heading * _pi / 180) > 0.9 && speed < 5", Mode::keep)};
  Rng rng(2);
  const auto h = tighten_hull(*d, box({{0, 20}, {300, 60}}), rs, rng);
  ASSERT_TRUE(h.inner);
  EXPECT_LE(h.outer[0].hi, 5.2);
  EXPECT_GE(h.outer[0].hi, 5.0);
  EXPECT_LE(h.outer[1].lo, 334.16);
  EXPECT_GT(h.outer[1].lo, 330);
  EXPECT_GE(h.outer[1].hi, 25.84);
  EXPECT_LT(h.outer[1].hi, 30);
}

TEST(TightenHull, EmptySetIsProvedEmpty) {
  const auto d = nltest::xy(-1, 1);
  const std::vector<RestrictionPtr> rs{
      PredicateRestriction::from_expression(d, "x^2 + y^2 < 0.01", Mode::keep),
      PredicateRestriction::from_expression(d, "x > 0.5", Mode::keep)};
  Rng rng(3);
  const auto h = tighten_hull(*d, box({{-1, 1}, {-1, 1}}), rs, rng);
  EXPECT_FALSE(h.inner);
  EXPECT_TRUE(h.proved_empty);
}

}  // namespace
