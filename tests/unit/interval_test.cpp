// One-component interval algebra (docs/design.md §2, §3.1): Table 1 of the paper through
// intervote::difference, and arcs on a circular component. Every expectation is worked out by
// hand from the semantics, not copied from the library's output.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "intervote/error.hpp"
#include "intervote/geometry/interval.hpp"
#include "test_support.hpp"

namespace {

using intervote::Component;
using intervote::InputError;
using intervote::Interval;
using ivtest::sorted;
using Intervals = std::vector<Interval>;

const Component kX{"x", 0, 10, false};
const Component kHeading{"heading", 0, 360, true};

struct Split {
  Intervals outside;
  Intervals inside;
};

Split diff(const Component& c, Interval a, Interval v) {
  intervote::IntervalList outside, inside;
  intervote::difference(c, a, v, outside, inside);
  return {sorted(Intervals(outside.begin(), outside.end())),
          sorted(Intervals(inside.begin(), inside.end()))};
}

Intervals meet(const Component& c, Interval a, Interval v) {
  intervote::IntervalList out;
  intervote::intersection(c, a, v, out);
  return sorted(Intervals(out.begin(), out.end()));
}

// ---- Table 1, a = [2, 8] on a linear component ---------------------------------------------

TEST(Table1, ForbiddenLeftOfAKeepsA) {
  const Split s = diff(kX, {2, 8}, {0, 1});
  EXPECT_EQ(s.outside, (Intervals{{2, 8}}));
  EXPECT_TRUE(s.inside.empty());
}

TEST(Table1, ForbiddenRightOfAKeepsA) {
  const Split s = diff(kX, {2, 8}, {9, 10});
  EXPECT_EQ(s.outside, (Intervals{{2, 8}}));
  EXPECT_TRUE(s.inside.empty());
}

TEST(Table1, CoversTheRightEndGivesA1V1) {
  // a1 < v1 <= a2 <= v2: [a1, v1].
  EXPECT_EQ(diff(kX, {2, 8}, {5, 9}).outside, (Intervals{{2, 5}}));
  EXPECT_EQ(diff(kX, {2, 8}, {5, 9}).inside, (Intervals{{5, 8}}));
  EXPECT_EQ(diff(kX, {2, 8}, {5, 8}).outside, (Intervals{{2, 5}}));  // v2 = a2
  // v1 = a2: the restriction only touches a; the closure keeps all of a.
  EXPECT_EQ(diff(kX, {2, 8}, {8, 9}).outside, (Intervals{{2, 8}}));
}

TEST(Table1, CoversTheLeftEndGivesV2A2) {
  // v1 <= a1 <= v2 < a2: [v2, a2].
  EXPECT_EQ(diff(kX, {2, 8}, {1, 5}).outside, (Intervals{{5, 8}}));
  EXPECT_EQ(diff(kX, {2, 8}, {1, 5}).inside, (Intervals{{2, 5}}));
  EXPECT_EQ(diff(kX, {2, 8}, {2, 5}).outside, (Intervals{{5, 8}}));  // v1 = a1
  EXPECT_EQ(diff(kX, {2, 8}, {0, 2}).outside, (Intervals{{2, 8}}));  // v2 = a1: touches only
}

TEST(Table1, CoveringAEmptiesIt) {
  EXPECT_TRUE(diff(kX, {2, 8}, {1, 9}).outside.empty());
  EXPECT_TRUE(diff(kX, {2, 8}, {2, 8}).outside.empty());
  EXPECT_EQ(diff(kX, {2, 8}, {1, 9}).inside, (Intervals{{2, 8}}));
}

TEST(Table1, StrictlyInsideSplitsA) {
  const Split s = diff(kX, {2, 8}, {4, 6});
  EXPECT_EQ(s.outside, (Intervals{{2, 4}, {6, 8}}));
  EXPECT_EQ(s.inside, (Intervals{{4, 6}}));
}

TEST(Table1, DiscreteValueHitIsRemoved) {
  const Split s = diff(kX, {3, 3}, {3, 5});
  EXPECT_TRUE(s.outside.empty());
  EXPECT_EQ(s.inside, (Intervals{{3, 3}}));
  EXPECT_TRUE(diff(kX, {3, 3}, {3, 3}).outside.empty());
  EXPECT_EQ(diff(kX, {3, 3}, {4, 5}).outside, (Intervals{{3, 3}}));
}

TEST(Table1, TouchingAtOnePointKeepsTheInterval) {
  // [1,3] \ [3,5] = [1,3), whose closure is [1,3].
  const Split s = diff(kX, {1, 3}, {3, 5});
  EXPECT_EQ(s.outside, (Intervals{{1, 3}}));
  EXPECT_EQ(s.inside, (Intervals{{3, 3}}));
}

TEST(Table1, APointForbiddenInsideAnIntervalRemovesNothing) {
  // cl([2,8] \ {5}) = [2,8].
  EXPECT_EQ(diff(kX, {2, 8}, {5, 5}).outside, (Intervals{{2, 8}}));
}

// ---- make_interval, wrap, printing ------------------------------------------------------------

TEST(MakeInterval, LinearBoundsAreCheckedAndKept) {
  EXPECT_EQ(intervote::make_interval(kX, 2, 5, true, "f"), (Interval{2, 5}));
  EXPECT_EQ(intervote::make_interval(kX, 4, 4, true, "f"), (Interval{4, 4}));
  // A restriction may reach past the domain.
  EXPECT_EQ(intervote::make_interval(kX, -3, 15, false, "f"), (Interval{-3, 15}));
  EXPECT_THROW(intervote::make_interval(kX, -3, 5, true, "f"), InputError);
  EXPECT_THROW(intervote::make_interval(kX, 5, 11, true, "f"), InputError);
  EXPECT_THROW(intervote::make_interval(kX, 5, 2, true, "f"), InputError);
  EXPECT_THROW(intervote::make_interval(kX, 5, 2, false, "f"), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(intervote::make_interval(kX, nan, 2, false, "f"), InputError);
  EXPECT_THROW(intervote::make_interval(kX, 0, inf, false, "f"), InputError);
  EXPECT_THROW(intervote::make_interval(kHeading, nan, 2, false, "f"), InputError);
}

TEST(MakeInterval, ErrorNamesTheField) {
  try {
    intervote::make_interval(kX, 5, 2, true, "behaviors[2].propose.x");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "behaviors[2].propose.x");
    EXPECT_EQ(std::string(e.what()).rfind("behaviors[2].propose.x", 0), 0u) << e.what();
  }
}

TEST(MakeInterval, ArcThroughTheSeam) {
  const Interval v = intervote::make_interval(kHeading, 350, 10, true, "f");
  EXPECT_EQ(v.lo, 350);
  EXPECT_EQ(v.hi, 10);  // stored as written: lo > hi passes through the seam
  EXPECT_EQ(intervote::width(kHeading, v), 20);
}

TEST(MakeInterval, BoundsAreStoredExactly) {
  // Nothing is shifted by the period, so the user's doubles come back bit for bit ...
  const Interval v = intervote::make_interval(kHeading, 350.3, 10.7, true, "f");
  EXPECT_EQ(v.lo, 350.3);
  EXPECT_EQ(v.hi, 10.7);
  // ... also on a circle that does not start at 0 (-180 + fmod(10.7 + 180, 360) is not 10.7).
  const Component signed_heading{"h", -180, 180, true};
  EXPECT_EQ(intervote::make_interval(signed_heading, 10.7, -169.3, true, "f"),
            (Interval{10.7, -169.3}));
  EXPECT_EQ(intervote::make_interval(signed_heading, -179.9, 179.9, true, "f"),
            (Interval{-179.9, 179.9}));
}

TEST(MakeInterval, OperationsKeepTheExactBounds) {
  const Interval v = intervote::make_interval(kHeading, 350.3, 10.7, true, "f");
  // [350.3, 10.7] minus [0, 5]: [350.3, 360] and [5, 10.7], the same doubles.
  const Split s = diff(kHeading, v, {0, 5});
  EXPECT_EQ(s.outside, (Intervals{{5, 10.7}, {350.3, 360}}));
  EXPECT_EQ(s.inside, (Intervals{{0, 5}}));
  // The whole circle minus it is [10.7, 350.3].
  EXPECT_EQ(diff(kHeading, {0, 360}, v).outside, (Intervals{{10.7, 350.3}}));
  // Meeting [355.1, 20]: [355.1, 10.7]; meeting the whole circle: v itself.
  EXPECT_EQ(meet(kHeading, v, {355.1, 20}), (Intervals{{355.1, 10.7}}));
  EXPECT_EQ(meet(kHeading, v, {0, 360}), (Intervals{{350.3, 10.7}}));
  // Hull with [20.2, 30.4]: the gap 30.4..350.3 is the largest, so [350.3, 30.4].
  EXPECT_EQ(intervote::hull(kHeading, {v, {20.2, 30.4}}), (Interval{350.3, 30.4}));
  // On a circle starting at -180: [170.3, -169.3] minus [-175.1, -170.2] keeps -169.3 and 170.3.
  const Component signed_heading{"h", -180, 180, true};
  const Interval w = intervote::make_interval(signed_heading, 170.3, -169.3, true, "f");
  EXPECT_EQ(diff(signed_heading, w, {-175.1, -170.2}).outside,
            (Intervals{{-170.2, -169.3}, {170.3, -175.1}}));
}

TEST(MakeInterval, CircularCases) {
  using intervote::make_interval;
  EXPECT_EQ(make_interval(kHeading, 10, 20, true, "f"), (Interval{10, 20}));
  EXPECT_EQ(make_interval(kHeading, 10, 20, true, "f").hi, 20);  // printed as stored
  // The whole circle, and its printing: [min, max].
  EXPECT_EQ(make_interval(kHeading, 0, 360, true, "f"), (Interval{0, 360}));
  EXPECT_EQ(make_interval(kHeading, 0, 360, true, "f").hi, 360);
  EXPECT_EQ(intervote::width(kHeading, {0, 360}), 360);
  // [10, 370] spans a period: the whole circle, stored as [0, 360].
  EXPECT_EQ(make_interval(kHeading, 10, 370, false, "f"), (Interval{0, 360}));
  EXPECT_EQ(intervote::width(kHeading, make_interval(kHeading, 10, 370, false, "f")), 360);
  // [10, 0] goes the long way round: 350 degrees, written with hi = max rather than min.
  EXPECT_EQ(make_interval(kHeading, 10, 0, true, "f"), (Interval{10, 360}));
  EXPECT_EQ(intervote::width(kHeading, make_interval(kHeading, 10, 0, true, "f")), 350);
  // 360 is the same point as 0.
  EXPECT_EQ(make_interval(kHeading, 360, 10, true, "f"), (Interval{0, 10}));
  EXPECT_EQ(make_interval(kHeading, 5, 5, true, "f"), (Interval{5, 5}));
  // Restrictions may be written past the domain; they wrap onto the circle.
  EXPECT_EQ(make_interval(kHeading, -10, 10, false, "f"), (Interval{350, 10}));
  EXPECT_EQ(make_interval(kHeading, 370, 380, false, "f"), (Interval{10, 20}));
  // Proposals may not.
  EXPECT_THROW(make_interval(kHeading, -10, 10, true, "f"), InputError);
  EXPECT_THROW(make_interval(kHeading, 10, 361, true, "f"), InputError);
}

TEST(Circle, Wrap) {
  EXPECT_EQ(intervote::wrap(kHeading, 370), 10);
  EXPECT_EQ(intervote::wrap(kHeading, -10), 350);
  EXPECT_EQ(intervote::wrap(kHeading, 360), 0);
  EXPECT_EQ(intervote::wrap(kHeading, 720), 0);
  EXPECT_EQ(intervote::wrap(kHeading, 359), 359);
  EXPECT_EQ(intervote::wrap(kX, 370), 370);  // identity on a linear component
  const Component signed_heading{"h", -180, 180, true};
  EXPECT_EQ(intervote::wrap(signed_heading, 190), -170);
  EXPECT_EQ(intervote::wrap(signed_heading, 180), -180);
}

TEST(Circle, GeodesicDistance) {
  EXPECT_EQ(intervote::distance(kHeading, 350, 10), 20);
  EXPECT_EQ(intervote::distance(kHeading, 10, 350), 20);
  EXPECT_EQ(intervote::distance(kHeading, 0, 180), 180);
  EXPECT_EQ(intervote::distance(kHeading, 0, 360), 0);
  EXPECT_EQ(intervote::distance(kHeading, 90, 300), 150);
  EXPECT_EQ(intervote::distance(kHeading, 370, 350), 20);  // a value past the domain
  EXPECT_EQ(intervote::distance(kX, 2, 8), 6);
}

TEST(Circle, Width) {
  EXPECT_EQ(intervote::width(kHeading, {350, 10}), 20);  // through the seam
  EXPECT_EQ(intervote::width(kHeading, {10, 350}), 340);
  EXPECT_EQ(intervote::width(kHeading, {0, 360}), 360);  // the whole circle
  EXPECT_EQ(intervote::width(kHeading, {5, 5}), 0);      // a point
  EXPECT_EQ(intervote::width(kHeading, {300, 360}), 60);
  EXPECT_EQ(intervote::width(kHeading, {300, 0}), 60);  // the same arc, ending at min
  EXPECT_EQ(intervote::width(kX, {2, 8}), 6);
  EXPECT_EQ(intervote::width(kX, {3, 3}), 0);
  const Component signed_heading{"h", -180, 180, true};
  EXPECT_EQ(intervote::width(signed_heading, {170, -170}), 20);
  EXPECT_EQ(intervote::width(signed_heading, {-180, 180}), 360);
}

TEST(Circle, ContainsModuloThePeriod) {
  const Interval arc{350, 10};
  for (double x : {350.0, 355.0, 359.5, 0.0, 360.0, 5.0, 10.0})
    EXPECT_TRUE(intervote::contains(kHeading, arc, x)) << x;
  for (double x : {349.0, 10.5, 180.0, 90.0})
    EXPECT_FALSE(intervote::contains(kHeading, arc, x)) << x;
  for (double x : {0.0, 90.0, 359.9})
    EXPECT_TRUE(intervote::contains(kHeading, {0, 360}, x)) << x;
  // An arc ending at the seam contains the seam whichever way its end is written.
  for (const Interval& v : {Interval{300, 360}, Interval{300, 0}}) {
    for (double x : {300.0, 330.0, 360.0, 0.0})
      EXPECT_TRUE(intervote::contains(kHeading, v, x)) << v.hi << " " << x;
    for (double x : {299.0, 0.5, 180.0})
      EXPECT_FALSE(intervote::contains(kHeading, v, x)) << v.hi << " " << x;
  }
  EXPECT_TRUE(intervote::contains(kX, {2, 8}, 2));
  EXPECT_TRUE(intervote::contains(kX, {2, 8}, 8));
  EXPECT_FALSE(intervote::contains(kX, {2, 8}, 1.99));
}

TEST(Circle, MidpointAlongTheArc) {
  EXPECT_EQ(intervote::midpoint(kHeading, {350, 10}), 0);
  EXPECT_EQ(intervote::midpoint(kHeading, {300, 40}), 350);
  EXPECT_EQ(intervote::midpoint(kHeading, {10, 20}), 15);
  EXPECT_EQ(intervote::midpoint(kHeading, {0, 360}), 180);  // min + P/2
  EXPECT_EQ(intervote::midpoint(kX, {2, 8}), 5);
}

TEST(Circle, NearestPointOfAnArc) {
  const Interval arc{350, 10};
  EXPECT_EQ(intervote::nearest(kHeading, arc, 20), 10);
  EXPECT_EQ(intervote::nearest(kHeading, arc, 100), 10);
  EXPECT_EQ(intervote::nearest(kHeading, arc, 340), 350);
  EXPECT_EQ(intervote::nearest(kHeading, arc, 5), 5);
  EXPECT_EQ(intervote::nearest(kX, {2, 8}, 9), 8);
  EXPECT_EQ(intervote::nearest(kX, {2, 8}, -1), 2);
}

TEST(Circle, Intersects) {
  EXPECT_TRUE(intervote::intersects(kHeading, {350, 10}, {10, 20}));  // touch at 10
  EXPECT_FALSE(intervote::intersects(kHeading, {350, 10}, {11, 20}));
  EXPECT_TRUE(intervote::intersects(kHeading, {300, 60}, {30, 330}));
  EXPECT_TRUE(intervote::intersects(kHeading, {340, 350}, {0, 360}));
  EXPECT_FALSE(intervote::intersects(kX, {0, 1}, {2, 3}));
}

// ---- difference and intersection of arcs -------------------------------------------------------

TEST(CircleDifference, WholeCircleMinusAnArcIsOneArcThroughTheSeam) {
  const Split s = diff(kHeading, {0, 360}, {40, 80});
  ASSERT_EQ(s.outside.size(), 1u);
  EXPECT_EQ(s.outside[0].lo, 80);
  EXPECT_EQ(s.outside[0].hi, 40);  // [80, 40], stored as printed
  EXPECT_EQ(intervote::width(kHeading, s.outside[0]), 320);
  EXPECT_EQ(s.inside, (Intervals{{40, 80}}));
}

TEST(CircleDifference, WholeCircleMinusAnArcAcrossTheSeam) {
  // 360 minus [350, 10] leaves [10, 350].
  EXPECT_EQ(diff(kHeading, {0, 360}, {350, 10}).outside, (Intervals{{10, 350}}));
}

TEST(CircleDifference, WholeCircleMinusAnArcEndingAtTheSeam) {
  // 360 minus [300, 360] (or [300, 0]) leaves [0, 300]; minus [0, 60] it leaves [60, 360]:
  // a result is written with hi = max rather than min.
  EXPECT_EQ(diff(kHeading, {0, 360}, {300, 360}).outside, (Intervals{{0, 300}}));
  EXPECT_EQ(diff(kHeading, {0, 360}, {300, 0}).outside, (Intervals{{0, 300}}));
  EXPECT_EQ(diff(kHeading, {0, 360}, {0, 60}).outside, (Intervals{{60, 360}}));
}

TEST(CircleDifference, ResultsEndAtMaxRatherThanMin) {
  // [300, 60] minus [0, 90] = [300, 360], not [300, 0].
  const Split s = diff(kHeading, {300, 60}, {0, 90});
  EXPECT_EQ(s.outside, (Intervals{{300, 360}}));
  EXPECT_EQ(s.inside, (Intervals{{0, 60}}));
  // [300, 0] minus [330, 340] = [300, 330] and [340, 360].
  EXPECT_EQ(diff(kHeading, {300, 0}, {330, 340}).outside, (Intervals{{300, 330}, {340, 360}}));
  // [300, 60] meets [200, 0] in [300, 360].
  EXPECT_EQ(meet(kHeading, {300, 60}, {200, 0}), (Intervals{{300, 360}}));
}

TEST(CircleDifference, ArcAcrossTheSeamMinusAnArcInsideIt) {
  // [300, 60] minus [350, 10] = [300, 350] and [10, 60].
  const Split s = diff(kHeading, {300, 60}, {350, 10});
  EXPECT_EQ(s.outside, (Intervals{{10, 60}, {300, 350}}));
  EXPECT_EQ(s.inside, (Intervals{{350, 10}}));
}

TEST(CircleDifference, ArcAcrossTheSeamMinusAnArcAfterTheSeam) {
  // [350, 10] minus [0, 5] = [350, 360] and [5, 10]: the seam point itself is forbidden.
  const Split s = diff(kHeading, {350, 10}, {0, 5});
  EXPECT_EQ(s.outside, (Intervals{{5, 10}, {350, 360}}));
  EXPECT_EQ(s.inside, (Intervals{{0, 5}}));
}

TEST(CircleDifference, ArcMinusAnArcMeetingBothEnds) {
  // [300, 60] minus [30, 330] = [330, 30], and the intersection is two arcs.
  const Split s = diff(kHeading, {300, 60}, {30, 330});
  EXPECT_EQ(s.outside, (Intervals{{330, 30}}));
  EXPECT_EQ(s.inside, (Intervals{{30, 60}, {300, 330}}));
}

TEST(CircleDifference, CoveredArcIsRemoved) {
  EXPECT_TRUE(diff(kHeading, {350, 10}, {340, 20}).outside.empty());
  EXPECT_TRUE(diff(kHeading, {350, 10}, {0, 360}).outside.empty());
  EXPECT_TRUE(diff(kHeading, {0, 360}, {0, 360}).outside.empty());
}

TEST(CircleDifference, ComplementTouchingBothEndsKeepsTheArc) {
  // [350, 10] minus [10, 350]: they share only the points 10 and 350.
  EXPECT_EQ(diff(kHeading, {350, 10}, {10, 350}).outside, (Intervals{{350, 10}}));
}

TEST(CircleDifference, DisjointArcIsKept) {
  EXPECT_EQ(diff(kHeading, {350, 10}, {90, 180}).outside, (Intervals{{350, 10}}));
}

TEST(CircleIntersection, TwoArcsMeetTwice) {
  EXPECT_EQ(meet(kHeading, {300, 60}, {30, 330}), (Intervals{{30, 60}, {300, 330}}));
}

TEST(CircleIntersection, AcrossTheSeam) {
  EXPECT_EQ(meet(kHeading, {350, 10}, {0, 20}), (Intervals{{0, 10}}));
  EXPECT_EQ(meet(kHeading, {350, 10}, {340, 355}), (Intervals{{350, 355}}));
  EXPECT_EQ(meet(kHeading, {350, 10}, {340, 5}), (Intervals{{350, 5}}));  // both through it
  EXPECT_EQ(meet(kHeading, {350, 10}, {0, 360}), (Intervals{{350, 10}}));
  EXPECT_EQ(meet(kHeading, {0, 360}, {40, 80}), (Intervals{{40, 80}}));
  EXPECT_TRUE(meet(kHeading, {350, 10}, {20, 30}).empty());
}

TEST(LinearIntersection, Cases) {
  EXPECT_EQ(meet(kX, {2, 8}, {5, 12}), (Intervals{{5, 8}}));
  EXPECT_EQ(meet(kX, {2, 8}, {8, 12}), (Intervals{{8, 8}}));
  EXPECT_TRUE(meet(kX, {2, 8}, {9, 12}).empty());
}

// ---- hull ---------------------------------------------------------------------------------------

TEST(Hull, ArcsEitherSideOfTheSeam) {
  const Interval h = intervote::hull(kHeading, {{350, 360}, {0, 10}});
  EXPECT_EQ(h.lo, 350);
  EXPECT_EQ(intervote::width(kHeading, h), 20);
  EXPECT_EQ(h.hi, 10);
}

TEST(Hull, LeavesOutTheLargestGap) {
  // Gaps: 10..100 (90), 110..200 (90), 210..360 (150): the hull is [0, 210].
  EXPECT_EQ(intervote::hull(kHeading, {{0, 10}, {100, 110}, {200, 210}}), (Interval{0, 210}));
  // Gaps 200..300 (100) and 60..150 (90): the hull is [300, 200] through the seam.
  const Interval h = intervote::hull(kHeading, {{150, 200}, {300, 60}});
  EXPECT_EQ(h.lo, 300);
  EXPECT_EQ(h.hi, 200);
  EXPECT_EQ(intervote::width(kHeading, h), 260);
}

TEST(Hull, ArcInsideAnArcThroughTheSeam) {
  EXPECT_EQ(intervote::hull(kHeading, {{20, 40}, {80, 40}}), (Interval{80, 40}));
}

TEST(Hull, ArcThroughTheSeamCoversAnArcAfterIt) {
  // [300, 40] already contains [0, 10]: the hull is [300, 40], not [300, 10].
  EXPECT_EQ(intervote::hull(kHeading, {{0, 10}, {300, 40}}), (Interval{300, 40}));
  EXPECT_EQ(intervote::hull(kHeading, {{0, 60}, {300, 40}}), (Interval{300, 60}));
}

TEST(Hull, EqualGapsLeaveOutTheOneThatStartsFirst) {
  // Gaps 10..180 and 190..360 are both 170 wide; the first (from 10) is left out: [180, 10].
  const Interval h = intervote::hull(kHeading, {{0, 10}, {180, 190}});
  EXPECT_EQ(h.lo, 180);
  EXPECT_EQ(h.hi, 10);
}

TEST(Hull, CoveringArcsGiveTheWholeCircle) {
  // [0, 200] and [150, 10] cover the circle: the whole circle, [0, 360].
  EXPECT_EQ(intervote::hull(kHeading, {{0, 200}, {150, 10}}), (Interval{0, 360}));
  EXPECT_EQ(intervote::width(kHeading, intervote::hull(kHeading, {{0, 200}, {150, 10}})), 360);
  EXPECT_EQ(intervote::hull(kHeading, {{10, 20}, {0, 360}}), (Interval{0, 360}));
}

TEST(Hull, EndAHairPastTheSeamStaysInTheHull) {
  // On [0, 10): 10 + 1e-226 rounds to 10, yet [0, 1e-226] reaches past [5.625, 10]'s end at
  // the seam, so the hull runs through the seam to 1e-226 (a polygon region's hull lost it).
  const Component c{"c", 0, 10, true};
  EXPECT_EQ(intervote::hull(c, {{5.625, 10}, {0, 1e-226}}), (Interval{5.625, 1e-226}));
  EXPECT_EQ(intervote::hull(c, {{0, 1e-226}, {5.625, 10}}), (Interval{5.625, 1e-226}));
  // Two arcs from before the seam, one ending on it and one a hair past it, in either order.
  EXPECT_EQ(intervote::hull(c, {{5, 10}, {6, 1e-300}}), (Interval{5, 1e-300}));
  EXPECT_EQ(intervote::hull(c, {{6, 1e-300}, {5, 10}}), (Interval{5, 1e-300}));
  // The arc through the seam that starts first ends a hair later than the one after it.
  EXPECT_EQ(intervote::hull(c, {{5, 1e-300}, {6, 1e-310}}), (Interval{5, 1e-300}));
  // 0 and 10 are one point: nothing past the seam.
  EXPECT_EQ(intervote::hull(c, {{5.625, 10}, {0, 0}}), (Interval{5.625, 10}));
}

TEST(Hull, HoldsEveryEndNearTheSeam) {
  // Random arcs whose ends lie hairs either side of the seam (finer than an ulp of max near min):
  // the hull holds both ends of every part.
  const Component c{"c", 0, 10, true};
  const double ends[] = {0, 1e-300, 1e-17, 5, 10 - 1e-15, 10};
  std::mt19937_64 rng(11);
  auto pick = [&](std::size_t n) { return ends[rng() % n]; };
  for (int n = 0; n < 2000; ++n) {
    std::vector<Interval> parts(1 + rng() % 4);
    for (Interval& v : parts) {
      const double a = pick(5), b = pick(6);  // lo is never max
      v = a == b ? Interval{a, a} : Interval{a, b == 0 ? 10 : b};
    }
    const Interval h = intervote::hull(c, std::span<const Interval>(parts));
    for (const Interval& v : parts) {
      EXPECT_TRUE(intervote::contains(c, h, v.lo)) << n;
      EXPECT_TRUE(intervote::contains(c, h, v.hi)) << n;
    }
  }
}

TEST(Hull, Linear) {
  EXPECT_EQ(intervote::hull(kX, {{5, 7}, {1, 2}}), (Interval{1, 7}));
  EXPECT_EQ(intervote::hull(kX, {{3, 3}}), (Interval{3, 3}));
}

}  // namespace
