// Preference measures (docs/design.md §3.4, the paper's §3.3): each measure computed by hand on
// linear and circular components, combination over components, indifference, the tie tolerance.

#include <gtest/gtest.h>

#include <cmath>

#include "intervote/error.hpp"
#include "intervote/pipeline/alternative.hpp"
#include "intervote/vote/ballot.hpp"
#include "intervote/vote/measure.hpp"

namespace {

using intervote::Alternative;
using intervote::Box;
using intervote::Combine;
using intervote::Component;
using intervote::Domain;
using intervote::Interval;
using intervote::Measure;
using intervote::PreferenceOptions;
using intervote::Scale;

const Component kWide{"x", 0, 20, false};
const Component kHeading{"heading", 0, 360, true};

double measure(const Component& c, Measure m, Scale s, Interval v, Interval w) {
  return intervote::component_measure(c, m, s, v, w);
}
double hausdorff(const Component& c, Interval v, Interval w) {
  return measure(c, Measure::hausdorff, Scale::domain, v, w);
}

// ---- linear -------------------------------------------------------------------------------------

TEST(LinearMeasure, PaperDissemblanceExampleWithThePairScale) {
  // V = [6,7], W = [9,11]: (3 + 4) / (2 * (11 - 6)) = 7/10.
  EXPECT_DOUBLE_EQ(measure(kWide, Measure::dissemblance, Scale::pair, {6, 7}, {9, 11}), 0.7);
  EXPECT_DOUBLE_EQ(measure(kWide, Measure::dissemblance, Scale::pair, {9, 11}, {6, 7}), 0.7);
  EXPECT_EQ(measure(kWide, Measure::dissemblance, Scale::pair, {6, 7}, {6, 7}), 0.0);
  EXPECT_EQ(measure(kWide, Measure::dissemblance, Scale::pair, {4, 4}, {4, 4}), 0.0);
}

TEST(LinearMeasure, DissemblanceWithTheDomainScale) {
  // (3 + 4) / (2 * 20)
  EXPECT_DOUBLE_EQ(measure(kWide, Measure::dissemblance, Scale::domain, {6, 7}, {9, 11}), 7.0 / 40);
  EXPECT_DOUBLE_EQ(measure(kWide, Measure::dissemblance, Scale::domain, {0, 0}, {20, 20}), 1.0);
}

TEST(LinearMeasure, Hausdorff) {
  EXPECT_DOUBLE_EQ(hausdorff(kWide, {6, 7}, {9, 11}), 4.0 / 20);  // max(3, 4) / 20
  EXPECT_DOUBLE_EQ(hausdorff(kWide, {0, 20}, {10, 10}), 10.0 / 20);
  EXPECT_DOUBLE_EQ(hausdorff(kWide, {0, 0}, {20, 20}), 1.0);
  EXPECT_EQ(hausdorff(kWide, {3, 5}, {3, 5}), 0.0);
  // The scale only matters to dissemblance.
  EXPECT_DOUBLE_EQ(measure(kWide, Measure::hausdorff, Scale::pair, {6, 7}, {9, 11}), 0.2);
}

TEST(LinearMeasure, Median) {
  // |6.5 - 10| / 20
  EXPECT_DOUBLE_EQ(measure(kWide, Measure::median, Scale::domain, {6, 7}, {9, 11}), 3.5 / 20);
  // Same median, different widths: 0.
  EXPECT_EQ(measure(kWide, Measure::median, Scale::domain, {4, 6}, {0, 10}), 0.0);
}

// ---- circular: geodesic, P = 360, P/2 = 180 -----------------------------------------------------

TEST(CircularMeasure, HausdorffAcrossTheSeam) {
  // V = [350,10], W = [20,40]. Farthest point of V from W: 350 (30 away from 20). Farthest point
  // of W from V: 40 (30 away from 10). 30 / 180.
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {350, 10}, {20, 40}), 30.0 / 180);
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {20, 40}, {350, 10}), 30.0 / 180);
}

TEST(CircularMeasure, HausdorffOfOppositeArcs) {
  // V = [350,10], W = [170,190]. The point 0 of V is 170 from W (both ends); 350 is 160 from 190.
  // Symmetric: 170 / 180.
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {350, 10}, {170, 190}), 170.0 / 180);
}

TEST(CircularMeasure, HausdorffCountsTheFarthestInteriorPoint) {
  // V = [0,10] inside W = [0,350]. From W to V, the farthest point is 185 (175 from both ends of
  // V), not an endpoint of W: 175 / 180. The endpoint formula would say 340.
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {0, 10}, {0, 350}), 175.0 / 180);
  // V = [340,20] contains W = [350,10]: V's ends are 10 from W's ends.
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {340, 20}, {350, 10}), 10.0 / 180);
  // The arc [80,40] (through the seam) against [20,40]: 210 is 170 from [20,40].
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {20, 40}, {80, 40}), 170.0 / 180);
  // ... and against [120,200]: 340 is 140 from [120,200].
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {120, 200}, {80, 40}), 140.0 / 180);
  // Disjoint arcs [20,40] and [120,200]: 200 is 160 from 40; 20 is 100 from 120.
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {20, 40}, {120, 200}), 160.0 / 180);
}

TEST(CircularMeasure, HausdorffWithTheWholeCircle) {
  // The antipode of a point is 180 away from it.
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {0, 360}, {90, 90}), 1.0);
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {90, 90}, {0, 360}), 1.0);
  // 270 is 90 from the half circle [0,180].
  EXPECT_DOUBLE_EQ(hausdorff(kHeading, {0, 360}, {0, 180}), 0.5);
  EXPECT_EQ(hausdorff(kHeading, {0, 360}, {0, 360}), 0.0);
  EXPECT_EQ(hausdorff(kHeading, {350, 10}, {350, 10}), 0.0);
}

TEST(CircularMeasure, Dissemblance) {
  // g(350,20) + g(10,40) = 30 + 30, over P.
  EXPECT_DOUBLE_EQ(measure(kHeading, Measure::dissemblance, Scale::domain, {350, 10}, {20, 40}),
                   60.0 / 360);
  // The whole circle starts and ends at min = 0: g(0,90) + g(0,180) = 270.
  EXPECT_DOUBLE_EQ(measure(kHeading, Measure::dissemblance, Scale::domain, {0, 360}, {90, 180}),
                   270.0 / 360);
  // Pair scale: hull([350,10] ∪ [20,40]) = [350,40], 50 wide: 60 / 100.
  EXPECT_DOUBLE_EQ(measure(kHeading, Measure::dissemblance, Scale::pair, {350, 10}, {20, 40}), 0.6);
}

TEST(CircularMeasure, Median) {
  // Midpoints 0 and 180.
  EXPECT_DOUBLE_EQ(measure(kHeading, Measure::median, Scale::domain, {350, 10}, {170, 190}), 1.0);
  // Midpoints 0 and 30.
  EXPECT_DOUBLE_EQ(measure(kHeading, Measure::median, Scale::domain, {350, 10}, {20, 40}),
                   30.0 / 180);
  // The whole circle's midpoint is 180; [340, 20]'s is 0.
  EXPECT_DOUBLE_EQ(measure(kHeading, Measure::median, Scale::domain, {0, 360}, {340, 20}), 1.0);
}

// ---- combination over components, indifference --------------------------------------------------

const Domain kMotion({{"speed", 0, 3, false}, {"heading", 0, 360, true}});

Alternative goal() {
  return Alternative::from_bounds(kMotion, {{"speed", {1, 1}}, {"heading", {20, 40}}});
}

TEST(PreferenceMeasure, Combinations) {
  // Goal = [1,1] x [20,40] against [1,2.5] x [80,40]: speed max(0, 1.5)/3 = 0.5;
  // heading 170/180 (see above).
  const Box w{{1, 2.5}, {80, 40}};
  const double s = 0.5, h = 170.0 / 180;
  PreferenceOptions o;
  o.combine = Combine::sum;
  EXPECT_DOUBLE_EQ(intervote::preference_measure(kMotion, o, {goal()}, w), s + h);
  o.combine = Combine::max;
  EXPECT_DOUBLE_EQ(intervote::preference_measure(kMotion, o, {goal()}, w), h);
  o.combine = Combine::euclidean;
  EXPECT_DOUBLE_EQ(intervote::preference_measure(kMotion, o, {goal()}, w),
                   std::sqrt(s * s + h * h));
}

TEST(PreferenceMeasure, IndifferentComponentsAreLeftOut) {
  // GoFast: speed [1,3], any heading. Against [1,2.5] x [80,40]: only speed, 0.5/3.
  const Alternative fast = Alternative::from_bounds(kMotion, {{"speed", {1, 3}}});
  EXPECT_TRUE(fast.indifferent[1]);
  PreferenceOptions o;
  EXPECT_DOUBLE_EQ(intervote::preference_measure(kMotion, o, {fast}, {{1, 2.5}, {80, 40}}),
                   0.5 / 3);
  // A narrow heading would otherwise be far from "any heading"; indifference ignores it.
  EXPECT_DOUBLE_EQ(intervote::preference_measure(kMotion, o, {fast}, {{1, 2.5}, {5, 5}}), 0.5 / 3);
}

TEST(PreferenceMeasure, IndifferentEverywhereRanksAllEqual) {
  const Alternative any = Alternative::any(kMotion);
  PreferenceOptions o;
  const std::vector<Box> agenda{{{0, 3}, {0, 360}}, {{1, 1}, {20, 40}}, {{2, 3}, {100, 300}}};
  std::vector<double> m;
  m.reserve(agenda.size());
  for (const Box& b : agenda)
    m.push_back(intervote::preference_measure(kMotion, o, {any}, b));
  EXPECT_EQ(m, (std::vector<double>{0, 0, 0}));
  const intervote::Ballot ballot = intervote::rank_by_measure(m);
  ASSERT_EQ(ballot.groups(), 1u);
  EXPECT_EQ(ballot.order()[0], (std::vector<std::size_t>{0, 1, 2}));
  // No proposal at all: also 0.
  EXPECT_EQ(intervote::preference_measure(kMotion, o, {}, agenda[1]), 0.0);
}

TEST(PreferenceMeasure, SeveralProposalsTakeTheSmallest) {
  const Alternative low = Alternative::from_bounds(kMotion, {{"speed", {0, 0}}});
  const Alternative high = Alternative::from_bounds(kMotion, {{"speed", {3, 3}}});
  PreferenceOptions o;
  // Against [2.4,2.4]: 2.4/3 from low, 0.6/3 from high.
  EXPECT_DOUBLE_EQ(intervote::preference_measure(kMotion, o, {low, high}, {{2.4, 2.4}, {0, 360}}),
                   0.2);
}

// ---- tie tolerance ------------------------------------------------------------------------------

TEST(Tie, ToleranceIsRelativeWithAFloorOfOne) {
  using intervote::tie;
  EXPECT_TRUE(tie(1.0, 1.0));
  EXPECT_TRUE(tie(0.0, 1e-9));  // 1e-9 * max(1, 0, 1e-9) = 1e-9
  EXPECT_FALSE(tie(0.0, 1.1e-9));
  EXPECT_TRUE(tie(0.5, 0.5 + 0.9e-9));
  EXPECT_FALSE(tie(0.5, 0.5 + 1.1e-9));  // the floor is 1, not 0.5
  EXPECT_TRUE(tie(1000.0, 1000.0 + 0.9e-6));
  EXPECT_FALSE(tie(1000.0, 1000.0 + 1.1e-6));
  EXPECT_TRUE(tie(-1000.0, -1000.0 - 0.9e-6));
  EXPECT_TRUE(tie(1e-12, 5e-10));
}

TEST(Parse, MeasureNames) {
  EXPECT_EQ(intervote::parse_measure("dissemblance", "f"), Measure::dissemblance);
  EXPECT_EQ(intervote::parse_combine("euclidean", "f"), Combine::euclidean);
  EXPECT_EQ(intervote::parse_scale("pair", "f"), Scale::pair);
  EXPECT_THROW(intervote::parse_measure("jaccard", "f"), intervote::InputError);
  EXPECT_THROW(intervote::parse_combine("min", "f"), intervote::InputError);
  EXPECT_THROW(intervote::parse_scale("", "f"), intervote::InputError);
  EXPECT_EQ(intervote::to_string(Measure::hausdorff), "hausdorff");
}

}  // namespace
