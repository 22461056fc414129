// Predicates through the core's paving, driven by their separators: the s * tan(h) < 10
// scenario end to end with its hull on the boundary, a forbidden slab thinner than a cell, the
// seam, undefined points, and NLopt's witness search deciding a piece smaller than a paving cell
// (for a callable, which has no contractors).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "intervote/io/registry.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/paved_region.hpp"

namespace {

using namespace intervote;
using nlopt::PredicateRestriction;

std::shared_ptr<const Domain> motion() {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 80, false}});
}

TEST(PredicatePaving, SpeedTimesTanHeadingBelowTen) {
  const auto d = motion();
  const auto keep = PredicateRestriction::from_expression(
      d, "speed * tan(heading * _pi / 180) < 10", PredicateRestriction::Mode::keep);
  // GoFast proposes speed [10, 20] at any heading: at speed 10 the bound is heading < 45
  // degrees, at 20 it is atan(1/2) = 26.57: the piece's heading hull is [0, 45].
  const RegionPtr r = keep->apply(std::make_shared<BoxRegion>(d, Box{{10, 20}, {0, 80}}));
  ASSERT_EQ(r->pieces().size(), 1u);
  EXPECT_EQ(r->undecided(), 0u);
  // The cell holding the hull's end is contracted onto the boundary (speed >= 10 bounds the
  // heading's tangent by 1): within rounding of 45, not a cell past it.
  const Box h = r->hull();
  EXPECT_EQ(h[0], (Interval{10, 20}));
  EXPECT_EQ(h[1].lo, 0.0);
  EXPECT_GE(h[1].hi, 45.0);
  EXPECT_LE(h[1].hi, 45.0 + 1e-9);
  EXPECT_TRUE(r->contains({10, 44.9}));
  EXPECT_FALSE(r->contains({10, 45.1}));
  EXPECT_TRUE(r->contains({20, 26.5}));
  EXPECT_FALSE(r->contains({20, 26.6}));

  // Through the selector: every action satisfies the predicate.
  Options o;
  o.vote.tiebreak = TieBreak::first;
  for (const char* method : {"median", "uniform", "closest-current", "proposer", "chebyshev"}) {
    o.select.method = intervote::core_registry().make_selector(method);
    ActionSelector selector(d, o);
    const std::vector<Behavior> behaviors{
        {"GoFast", {Alternative::from_bounds(*d, {{"speed", {10, 20}}})}, {}},
        {"Steer", {Alternative::from_bounds(*d, {{"heading", {40, 80}}})}, {keep}}};
    const Decision dec = selector.decide(behaviors, Point{12, 60});
    ASSERT_TRUE(dec.action.has_value()) << method;
    const Point& a = *dec.action;
    EXPECT_LT(a[0] * std::tan(a[1] * std::numbers::pi / 180), 10.0 + 1e-9) << method;
  }
}

TEST(PredicatePaving, WitnessSearchDecidesAPieceSmallerThanACell) {
  const auto d = motion();
  // A square of side 2e-3 around (3.3, 7.7): far smaller than a cell (20/64 x 80/64), so no
  // cell is proved inside and no centre lies in it; NLopt's search finds a point. A callable
  // (a predicate string's contractors would cut the square out exactly).
  const auto keep = PredicateRestriction::from_callable(
      d,
      [](auto x) {
        using std::abs;
        using std::max;
        return max(abs(x[0] - 3.3) - 0.001, abs(x[1] - 7.7) - 0.001);
      },
      PredicateRestriction::Mode::keep);
  const RegionPtr r = keep->apply(std::make_shared<BoxRegion>(d, Box{{0, 20}, {0, 80}}));
  ASSERT_FALSE(r->empty());
  EXPECT_EQ(r->pieces().size(), 1u);
  EXPECT_EQ(r->undecided(), 0u);
  const auto& paved = dynamic_cast<const PavedRegion&>(*r);
  for (const auto& c : paved.paving())
    EXPECT_FALSE(c.proved);
}

// The same predicate with a circular heading and a proposal through the seam, heading
// [330, 60]: on [330, 360) tan is negative and every speed is admitted; on [0, 60] the bound is
// heading < atan(10 / speed), 45 degrees at speed 10. One piece through the seam, its hull the
// arc [330, 45 + at most a cell]. A selected action satisfies the predicate on either side.
TEST(PredicatePaving, SpeedTimesTanThroughTheSeam) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 360, true}});
  const auto keep = PredicateRestriction::from_expression(
      d, "speed * tan(heading * _pi / 180) < 10", PredicateRestriction::Mode::keep);
  const RegionPtr r = keep->apply(std::make_shared<BoxRegion>(d, Box{{10, 20}, {330, 60}}));
  ASSERT_EQ(r->pieces().size(), 1u);
  EXPECT_EQ(r->undecided(), 0u);
  const Box h = r->hull();
  EXPECT_EQ(h[0], (Interval{10, 20}));
  EXPECT_EQ(h[1].lo, 330.0);
  EXPECT_GE(h[1].hi, 45.0);
  EXPECT_LE(h[1].hi, 45.0 + 1e-9);
  EXPECT_TRUE(r->contains({15, 350}));
  EXPECT_TRUE(r->contains({15, 0}));
  EXPECT_TRUE(r->contains({12, 39}));   // 12 tan 39 = 9.72
  EXPECT_FALSE(r->contains({15, 35}));  // 15 tan 35 = 10.50
  EXPECT_FALSE(r->contains({15, 100}));
  Options o;
  o.vote.tiebreak = TieBreak::first;
  for (const char* method :
       {"median", "uniform", "normal-current", "closest-current", "proposer", "chebyshev"}) {
    o.select.method = intervote::core_registry().make_selector(method);
    const std::vector<Behavior> behaviors{
        {"GoFast", {Alternative::from_bounds(*d, {{"speed", {10, 20}}})}, {}},
        {"Steer", {Alternative::from_bounds(*d, {{"heading", {330, 60}}})}, {keep}}};
    for (const Point& current : {Point{12, 340}, Point{12, 30}}) {
      const Decision dec = ActionSelector(d, o).decide(behaviors, current);
      ASSERT_TRUE(dec.action.has_value()) << method;
      const Point& a = *dec.action;
      EXPECT_TRUE(keep->admits(a)) << method << " " << a[0] << ", " << a[1];
      const double t = a[0] * std::tan(a[1] * std::numbers::pi / 180);
      EXPECT_TRUE(t < 10.0 + 1e-9) << method << " " << a[0] << ", " << a[1];
    }
  }
}

std::vector<Box> piece_hulls(const RegionPtr& r) {
  std::vector<Box> out;
  for (const RegionPtr& p : r->pieces())
    out.push_back(p->hull());
  return out;
}

// A forbidden slab far thinner than a cell (c0 in [7.08, 7.26], a cell is 10/64 wide) splits the
// alternative into the two pieces the box algebra gives, exactly.
TEST(PredicatePaving, AThinForbiddenSlabSplitsTheAlternative) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", 0, 10, false}, {"c1", 0, 10, false}});
  const auto slab = PredicateRestriction::from_expression(d, "c0 >= 7.08 && c0 <= 7.26",
                                                          PredicateRestriction::Mode::forbid);
  const auto alternative = std::make_shared<BoxRegion>(d, Box{{4.05, 9.92}, {2, 3}});
  const RegionPtr r = slab->apply(alternative);
  EXPECT_EQ(r->undecided(), 0u);
  EXPECT_EQ(piece_hulls(r), (std::vector<Box>{{{4.05, 7.08}, {2, 3}}, {{7.26, 9.92}, {2, 3}}}));
  EXPECT_FALSE(r->contains({7.1, 2.5}));
  EXPECT_TRUE(r->contains({7.08, 2.5}));
  EXPECT_TRUE(r->contains({7.26, 2.5}));
  // Every cell is proved: the paving is the box algebra's answer.
  for (const auto& c : dynamic_cast<const PavedRegion&>(*r).paving())
    EXPECT_TRUE(c.proved);
  EXPECT_DOUBLE_EQ(r->measure(), (7.08 - 4.05) + (9.92 - 7.26));
}

// A bound written as a predicate gives the box path's hull: [31.46, 39.18] kept under
// c1 >= 39.18 && c1 <= 56.2 forbidden, not a cell wider.
TEST(PredicatePaving, ABoxWrittenAsAPredicateGivesTheBoxHull) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"c0", 0, 10, false}, {"c1", 0, 100, false}});
  const auto alternative = std::make_shared<BoxRegion>(d, Box{{1, 2}, {31.46, 47.5}});
  const RegionPtr r = PredicateRestriction::from_expression(d, "c1 >= 39.18 && c1 <= 56.2",
                                                            PredicateRestriction::Mode::forbid)
                          ->apply(alternative);
  EXPECT_EQ(piece_hulls(r), (std::vector<Box>{{{1, 2}, {31.46, 39.18}}}));
  const RegionPtr k = PredicateRestriction::from_expression(d, "c1 >= 39.18 && c1 <= 56.2",
                                                            PredicateRestriction::Mode::keep)
                          ->apply(alternative);
  EXPECT_EQ(piece_hulls(k), (std::vector<Box>{{{1, 2}, {39.18, 47.5}}}));
}

// Across the seam: heading < 10 || heading > 350 and abs(angdiff(heading, 0)) < 10 both keep the
// arc [350, 10] as one piece, exactly; forbidding it keeps [10, 350].
TEST(PredicatePaving, TheSeamIsExact) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 5, false}, {"heading", 0, 360, true}});
  const auto alternative = std::make_shared<BoxRegion>(d, Box{{1, 2}, {0, 360}});
  for (const char* text : {"heading < 10 || heading > 350", "abs(angdiff(heading, 0)) < 10"}) {
    SCOPED_TRACE(text);
    const RegionPtr keep =
        PredicateRestriction::from_expression(d, text, PredicateRestriction::Mode::keep)
            ->apply(alternative);
    EXPECT_EQ(keep->undecided(), 0u);
    EXPECT_EQ(piece_hulls(keep), (std::vector<Box>{{{1, 2}, {350, 10}}}));
    EXPECT_TRUE(keep->contains({1.5, 0}));
    EXPECT_TRUE(keep->contains({1.5, 355}));
    EXPECT_FALSE(keep->contains({1.5, 11}));
    const RegionPtr forbid =
        PredicateRestriction::from_expression(d, text, PredicateRestriction::Mode::forbid)
            ->apply(alternative);
    EXPECT_EQ(piece_hulls(forbid), (std::vector<Box>{{{1, 2}, {10, 350}}}));
  }
  // An arc through the seam contracted from both ends: angdiff(heading, 90) in [-100, -80]
  // is heading in [350, 10] again.
  const RegionPtr shifted = PredicateRestriction::from_expression(
                                d, "angdiff(heading, 90) >= -100 && angdiff(heading, 90) <= -80",
                                PredicateRestriction::Mode::keep)
                                ->apply(std::make_shared<BoxRegion>(d, Box{{1, 2}, {300, 60}}));
  ASSERT_EQ(piece_hulls(shifted).size(), 1u);
  const Box h = shifted->hull();
  EXPECT_NEAR(h[1].lo, 350, 1e-9);
  EXPECT_NEAR(h[1].hi, 10, 1e-9);
}

// Where the predicate is undefined nothing is proved: sqrt(speed - 5) <= 3 keeps speed in [5, 14]
// and no cell below 5 is proved, although the complement's contractor drops those points too.
TEST(PredicatePaving, UndefinedPointsAreNeverProved) {
  const auto d = motion();
  const RegionPtr r = PredicateRestriction::from_expression(d, "sqrt(speed - 5) <= 3",
                                                            PredicateRestriction::Mode::keep)
                          ->apply(std::make_shared<BoxRegion>(d, Box{{0, 20}, {0, 10}}));
  const Box h = r->hull();
  EXPECT_NEAR(h[0].lo, 5, 1e-9);
  EXPECT_NEAR(h[0].hi, 14, 1e-9);
  EXPECT_LE(h[0].lo, 5.0);
  EXPECT_GE(h[0].hi, 14.0);
  for (const auto& c : dynamic_cast<const PavedRegion&>(*r).paving())
    if (c.proved) {
      EXPECT_GE(c.box[0].lo, 5.0);
    }
  EXPECT_FALSE(r->contains({4.999, 1}));
  EXPECT_TRUE(r->contains({5, 1}));
  EXPECT_TRUE(r->contains({14, 1}));
  EXPECT_FALSE(r->contains({14.001, 1}));
}

// Two constraints in one paving: a disjunction's parts ([0, 1] and [9, 10]) that the next
// constraint's contraction ([4, 6]) misses leave nothing, at the first separation.
TEST(PredicatePaving, ADisjunctionsPartsMissedByTheNextContractionAreOutside) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, 10, false}, {"y", 0, 1, false}});
  using Mode = PredicateRestriction::Mode;
  const RestrictionPtr ends =
      PredicateRestriction::from_expression(d, "x <= 1 || x >= 9", Mode::keep);
  const RestrictionPtr middle =
      PredicateRestriction::from_expression(d, "x >= 4 && x <= 6", Mode::keep);
  const auto base = std::make_shared<BoxRegion>(d, Box{{0, 10}, {0, 1}});
  const PavedRegion both(base, {ends, middle});
  EXPECT_TRUE(both.empty());
  EXPECT_TRUE(both.paving().empty());
  // And the two in the other order keep what they share: nothing either.
  EXPECT_TRUE(PavedRegion(base, {middle, ends}).empty());
  // With an overlap: [0, 1] and [9, 10] against x >= 0.5: [0.5, 1] and [9, 10], two pieces.
  const RestrictionPtr right = PredicateRestriction::from_expression(d, "x >= 0.5", Mode::keep);
  const auto two = std::make_shared<PavedRegion>(base, std::vector<RestrictionPtr>{ends, right});
  EXPECT_EQ(piece_hulls(two), (std::vector<Box>{{{0.5, 1}, {0, 1}}, {{9, 10}, {0, 1}}}));
}

}  // namespace
