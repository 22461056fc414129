// Polygonisation handed to CGAL (docs/design.md §4): a predicate over two components and its
// polygonised twin (nlopt::polygonise -> cgal::PolygonRestriction) agree within the
// polygonisation's tolerance, on the regions and on whole decisions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/nlopt/polygonise.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"

namespace {

using namespace intervote;
using cgal::PolygonRestriction;
using nlopt::PredicateRestriction;

constexpr double kTolerance = 1.0 / 128;

// The part of box b (components 0 and 1) the predicate admits, kept by a CGAL polygon
// restriction (for a forbid predicate too: polygonise draws what it admits).
std::shared_ptr<PolygonRestriction> polygonised(const std::shared_ptr<const Domain>& d,
                                                const PredicateRestriction& p, const Box& b) {
  std::vector<PolygonRestriction::Shape> shapes;
  for (const nlopt::Polygon& poly : nlopt::polygonise(p, 0, 1, b, kTolerance))
    shapes.push_back({poly.outer, poly.holes});
  return std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{(*d)[0].name, (*d)[1].name}, shapes,
      PolygonRestriction::Mode::keep);
}

// Membership may differ only within one polygonisation cell of the predicate's boundary: where
// the predicate is proved constant on the cell-sized box around x, the two must agree.
void expect_same_set(const Domain& d, const Box& b, const Restriction& exact,
                     const Restriction& twin, Rng& rng, int& decided) {
  for (int k = 0; k < 2000; ++k) {
    Point x{rng.uniform(b[0].lo, b[0].hi), b[1].lo + rng.uniform() * width(d[1], b[1])};
    x[1] = wrap(d[1], x[1]);  // along the arc on a circle
    const double cx = width(d[0], b[0]) * kTolerance, cy = width(d[1], b[1]) * kTolerance;
    Box around{{std::max(d[0].min, x[0] - cx), std::min(d[0].max, x[0] + cx)},
               {x[1] - cy, x[1] + cy}};
    if (d[1].circular) around[1] = {wrap(d[1], x[1] - cy), wrap(d[1], x[1] + cy)};
    const Verdict v = exact.classify(around);
    if (v == Verdict::boundary) continue;
    ++decided;
    ASSERT_EQ(twin.admits(x), v == Verdict::inside) << x[0] << ", " << x[1];
    ASSERT_EQ(exact.admits(x), v == Verdict::inside);
  }
}

// s * tan(h) < 10 for speed [10, 20], heading [0, 80]: the area is the integral of
// atan(10 / s) (in degrees) over s, [s atan(10 / s) + 5 ln(s^2 + 100)] * 180 / pi.
TEST(PolygoniseToCgal, SpeedTimesTanAgreesWithThePredicate) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 80, false}});
  const auto p = PredicateRestriction::from_expression(d, "speed * tan(heading * _pi / 180) < 10",
                                                       PredicateRestriction::Mode::keep);
  const Box b{{10, 20}, {0, 80}};
  const auto twin = polygonised(d, *p, b);
  auto primitive = [](double s) { return s * std::atan(10 / s) + 5 * std::log(s * s + 100); };
  const double exact = (primitive(20) - primitive(10)) * 180 / std::numbers::pi;
  const RegionPtr base = std::make_shared<BoxRegion>(d, b);
  const RegionPtr polygon = twin->apply(base), paved = p->apply(base);
  ASSERT_EQ(polygon->kind(), "polygon");
  ASSERT_EQ(paved->kind(), "paved");
  // The boundary is about 25 degrees x 10 speed long: a cell of (10, 80) / 128 gives an area
  // error far below 1%; the paving's measure is an outer one.
  EXPECT_NEAR(polygon->measure(), exact, 0.005 * exact);
  EXPECT_GE(paved->measure(), exact);
  EXPECT_NEAR(paved->measure(), exact, 0.03 * exact);
  // Hulls: the same within a cell on each side.
  const Box hp = polygon->hull(), hq = paved->hull();
  for (std::size_t i = 0; i < 2; ++i) {
    const double cell = width((*d)[i], b[i]) / 64;
    EXPECT_NEAR(hp[i].lo, hq[i].lo, cell);
    EXPECT_NEAR(hp[i].hi, hq[i].hi, cell);
  }
  Rng rng(5);
  int decided = 0;
  expect_same_set(*d, b, *p, *twin, rng, decided);
  EXPECT_GT(decided, 1500);
}

// A forbidden disc across the heading's seam, and an annulus (a polygon with a hole).
TEST(PolygoniseToCgal, ForbiddenDiscAcrossTheSeamAndAnAnnulus) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 360, true}});
  const Box b{{0, 20}, {300, 60}};
  Rng rng(9);
  int decided = 0;
  // min(heading, 360 - heading): the angle to heading 0, across the seam.
  for (const char* text : {"(speed - 10)^2 + (min(heading, 360 - heading) / 12)^2 < 16",
                           "(speed - 10)^2 + (min(heading, 360 - heading) / 12)^2 < 36 && "
                           "(speed - 10)^2 + (min(heading, 360 - heading) / 12)^2 > 9"}) {
    for (auto mode : {PredicateRestriction::Mode::forbid, PredicateRestriction::Mode::keep}) {
      const auto p = PredicateRestriction::from_expression(d, text, mode);
      const auto twin = polygonised(d, *p, b);
      SCOPED_TRACE(text);
      expect_same_set(*d, b, *p, *twin, rng, decided);
    }
  }
  EXPECT_GT(decided, 6000);
}

// A whole decision with the predicate and with its polygonised twin: the same agenda (hulls
// within a cell), the same winner, and actions the predicate admits within a cell.
TEST(PolygoniseToCgal, DecisionsAgreeWithinTheTolerance) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 80, false}});
  const auto p = PredicateRestriction::from_expression(d, "speed * tan(heading * _pi / 180) < 10",
                                                       PredicateRestriction::Mode::keep);
  const auto twin = polygonised(d, *p, Box{{0, 20}, {0, 80}});
  auto behaviors = [&](const RestrictionPtr& r) {
    return std::vector<Behavior>{
        {"GoFast", {Alternative::from_bounds(*d, {{"speed", {12, 20}}})}, {}},
        {"Steer", {Alternative::from_bounds(*d, {{"heading", {30, 70}}})}, {r}},
        {"Slow", {Alternative::from_bounds(*d, {{"speed", {0, 6}}, {"heading", {10, 40}}})}, {}}};
  };
  for (const char* method : {"median", "closest-current", "proposer", "chebyshev"}) {
    Options o;
    o.select.method = intervote::core_registry().make_selector(method);
    o.vote.tiebreak = TieBreak::first;
    const ActionSelector selector(d, o);
    const Decision a = selector.decide(behaviors(p), Point{8, 50});
    const Decision b = selector.decide(behaviors(twin), Point{8, 50});
    SCOPED_TRACE(method);
    ASSERT_EQ(a.agenda.size(), b.agenda.size());
    for (std::size_t k = 0; k < a.agenda.size(); ++k)
      for (std::size_t i = 0; i < 2; ++i) {
        const double cell = (*d)[i].width() / 64;
        EXPECT_NEAR(a.agenda[k].hull[i].lo, b.agenda[k].hull[i].lo, cell);
        EXPECT_NEAR(a.agenda[k].hull[i].hi, b.agenda[k].hull[i].hi, cell);
      }
    ASSERT_EQ(a.winner, b.winner);
    ASSERT_TRUE(a.action && b.action);
    EXPECT_TRUE(p->admits(*a.action));
    EXPECT_TRUE(twin->admits(*b.action));
    const Point& x = *b.action;
    const Box around{{std::max(0.0, x[0] - 20 * kTolerance), x[0] + 20 * kTolerance},
                     {std::max(0.0, x[1] - 80 * kTolerance), x[1] + 80 * kTolerance}};
    EXPECT_NE(p->classify(around), Verdict::outside);
  }
}

}  // namespace
