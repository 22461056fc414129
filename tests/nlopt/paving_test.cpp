// Predicates through the core's paving: the s * tan(h) < 10 scenario end to end, and NLopt's
// witness search deciding a piece smaller than a paving cell.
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
  const Box h = r->hull();
  const double cell = 80.0 / 64;  // the paving's tolerance on heading
  EXPECT_EQ(h[0], (Interval{10, 20}));
  EXPECT_EQ(h[1].lo, 0.0);
  EXPECT_GE(h[1].hi, 45.0);
  EXPECT_LE(h[1].hi, 45.0 + cell);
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
  // cell is proved inside and no centre lies in it; NLopt's search finds a point.
  const auto keep = PredicateRestriction::from_expression(
      d, "abs(speed - 3.3) < 0.001 && abs(heading - 7.7) < 0.001",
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
  EXPECT_LE(h[1].hi, 45.0 + 360.0 / 64);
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

}  // namespace
