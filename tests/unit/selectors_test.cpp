// Point selectors (docs/design.md §3.7): each returns a point of the exact winning region;
// median is repaired into non-convex regions; closest-current keeps an inside current value.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

#include "intervote/error.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/select/point_selectors.hpp"

namespace {

using intervote::Alternative;
using intervote::Box;
using intervote::BoxRegion;
using intervote::Domain;
using intervote::Point;
using intervote::PreferenceOptions;
using intervote::Rng;
using intervote::SelectionContext;

const auto kSquare = std::make_shared<const Domain>(
    std::vector<intervote::Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});
const auto kCircle =
    std::make_shared<const Domain>(std::vector<intervote::Component>{{"heading", 0, 360, true}});
const auto kMotion = std::make_shared<const Domain>(
    std::vector<intervote::Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});

const std::vector<Box> kRingBoxes{
    {{0, 4}, {0, 10}}, {{6, 10}, {0, 10}}, {{4, 6}, {0, 4}}, {{4, 6}, {6, 10}}};

// Owns what a SelectionContext refers to.
struct Fixture {
  BoxRegion region;
  Box hull;
  std::vector<std::vector<Alternative>> proposals;
  std::optional<Point> current;
  PreferenceOptions preference;
  std::vector<intervote::Behavior> behaviors;

  Fixture(std::shared_ptr<const Domain> d, std::vector<Box> boxes,
          std::optional<Point> cur = std::nullopt, std::vector<Alternative> own = {})
      : region(std::move(d), std::move(boxes)),
        hull(region.hull()),
        proposals{std::move(own)},
        current(std::move(cur)) {}

  std::optional<Point> select(
      const intervote::PointSelector& s, std::uint64_t seed = 1,
      intervote::WholeCircleMedian whole = intervote::WholeCircleMedian::midpoint) const {
    const SelectionContext ctx{region, hull, 0, proposals, current, preference, behaviors, whole};
    Rng rng(seed);
    return s.select(ctx, rng);
  }
};

// ---- median -------------------------------------------------------------------------------------

TEST(MedianSelector, CentreOfABox) {
  const Fixture f(kSquare, {{{0, 2}, {0, 4}}});
  EXPECT_EQ(f.select(intervote::MedianSelector{}), (Point{1, 2}));
}

TEST(MedianSelector, CentreOfAnArcThroughTheSeam) {
  const Fixture f(kMotion, {{{1, 2}, {350, 10}}});
  EXPECT_EQ(f.select(intervote::MedianSelector{}), (Point{1.5, 0}));
}

TEST(MedianSelector, AWholeCircleTakesTheCurrentHeadingWhenAsked) {
  // Speed [1, 2] × every heading: the literal median heads south (180); the option keeps the
  // current heading, 37. A heading interval short of the whole circle keeps its midpoint.
  const Fixture whole(kMotion, {{{1, 2}, {0, 360}}}, Point{0.5, 37});
  EXPECT_EQ(whole.select(intervote::MedianSelector{}), (Point{1.5, 180}));
  EXPECT_EQ(whole.select(intervote::MedianSelector{}, 1, intervote::WholeCircleMedian::current),
            (Point{1.5, 37}));
  const Fixture arc(kMotion, {{{1, 2}, {10, 350}}}, Point{0.5, 37});
  EXPECT_EQ(arc.select(intervote::MedianSelector{}, 1, intervote::WholeCircleMedian::current),
            (Point{1.5, 180}));
  // Without a current action the midpoint stays.
  const Fixture none(kMotion, {{{1, 2}, {0, 360}}});
  EXPECT_EQ(none.select(intervote::MedianSelector{}, 1, intervote::WholeCircleMedian::current),
            (Point{1.5, 180}));
}

TEST(MedianSelector, RepairedIntoARing) {
  const Fixture f(kSquare, kRingBoxes);
  ASSERT_FALSE(f.region.contains({5, 5}));  // the hull median is in the hole
  const auto p = f.select(intervote::MedianSelector{});
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(f.region.contains(*p));
  // Nearest ring points to (5,5) are 1 away (normalised 0.1): the middles of the hole's sides.
  EXPECT_NEAR(intervote::normalized_distance(*kSquare, *p, {5, 5}), 0.1, 1e-12);
}

TEST(MedianSelector, RepairedIntoTwoArcs) {
  // Heading [0,50] and [130,180]: the hull is [0,180], its median 90 lies in the gap; the
  // region's nearest points are 50 and 130, both 40 away.
  const Fixture f(kCircle, {{{0, 50}}, {{130, 180}}});
  EXPECT_EQ(f.hull, (Box{{0, 180}}));
  const auto p = f.select(intervote::MedianSelector{});
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(f.region.contains(*p));
  EXPECT_DOUBLE_EQ(intervote::distance((*kCircle)[0], (*p)[0], 90), 40);
}

TEST(MedianSelector, EmptyRegionGivesNothing) {
  const Fixture f(kSquare, {});
  EXPECT_FALSE(f.select(intervote::MedianSelector{}).has_value());
  EXPECT_FALSE(f.select(intervote::UniformSelector{}).has_value());
  EXPECT_FALSE(f.select(intervote::NormalCurrentSelector(0.1, 10)).has_value());
}

// ---- uniform ------------------------------------------------------------------------------------

TEST(UniformSelector, StaysInTheRingAndReachesEveryCell) {
  const Fixture f(kSquare, kRingBoxes);
  std::vector<int> hits(kRingBoxes.size(), 0);
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const auto p = f.select(intervote::UniformSelector{}, seed);
    ASSERT_TRUE(p.has_value());
    ASSERT_TRUE(f.region.contains(*p)) << (*p)[0] << ", " << (*p)[1];
    for (std::size_t i = 0; i < kRingBoxes.size(); ++i)
      if (intervote::contains(*kSquare, kRingBoxes[i], *p)) ++hits[i];
  }
  for (int h : hits)
    EXPECT_GT(h, 0);
}

TEST(UniformSelector, WeightsBoxesByArea) {
  // Areas 3 and 1: about 3/4 of the draws in the first box.
  const Fixture f(kSquare, {{{0, 3}, {0, 1}}, {{5, 6}, {0, 1}}});
  const int n = 4000;
  int first = 0;
  for (int i = 0; i < n; ++i) {
    const auto p = f.select(intervote::UniformSelector{}, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(f.region.contains(*p));
    if ((*p)[0] <= 3) ++first;
  }
  EXPECT_NEAR(static_cast<double>(first) / n, 0.75, 0.03);
}

TEST(UniformSelector, DegenerateComponentIsPinned) {
  const Fixture f(kMotion, {{{2, 2}, {350, 10}}});
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const auto p = f.select(intervote::UniformSelector{}, seed);
    EXPECT_EQ((*p)[0], 2);
    EXPECT_TRUE(f.region.contains(*p));
    const double h = (*p)[1];
    EXPECT_TRUE((h >= 350 && h < 360) || (h >= 0 && h <= 10)) << h;  // wrapped onto [0,360)
  }
}

// ---- normal-current -----------------------------------------------------------------------------

TEST(NormalCurrentSelector, NormalAroundAnInsideCurrentValue) {
  // sigma = 0.02 * width = 0.2, current (2,2) well inside the cell [0,4] x [0,10].
  const Fixture f(kSquare, kRingBoxes, Point{2, 2});
  const intervote::NormalCurrentSelector s(0.02, 1000);
  const int n = 2000;
  double sx = 0, sy = 0, sxx = 0;
  for (int i = 0; i < n; ++i) {
    const auto p = f.select(s, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(f.region.contains(*p));
    sx += (*p)[0];
    sy += (*p)[1];
    sxx += ((*p)[0] - 2) * ((*p)[0] - 2);
  }
  EXPECT_NEAR(sx / n, 2.0, 0.03);
  EXPECT_NEAR(sy / n, 2.0, 0.03);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.2, 0.02);
}

TEST(NormalCurrentSelector, UniformWhenTheCurrentValueIsOutside) {
  const Fixture f(kSquare, kRingBoxes, Point{5, 5});  // in the hole
  const intervote::NormalCurrentSelector s(0.01, 1000);
  std::set<std::size_t> cells;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const auto p = f.select(s, seed);
    ASSERT_TRUE(f.region.contains(*p));
    for (std::size_t i = 0; i < kRingBoxes.size(); ++i)
      if (intervote::contains(*kSquare, kRingBoxes[i], *p)) cells.insert(i);
  }
  EXPECT_EQ(cells.size(), 4u);  // not concentrated near (5,5)
}

TEST(NormalCurrentSelector, WithoutCurrentValueOrWithAPinnedComponent) {
  const Fixture none(kSquare, kRingBoxes);
  const intervote::NormalCurrentSelector s(0.1, 1000);
  for (std::uint64_t seed = 0; seed < 50; ++seed)
    EXPECT_TRUE(none.region.contains(*none.select(s, seed)));
  // Speed pinned to 1 by the hull; heading normal around 25 inside [20,40], wrapped.
  const Fixture pinned(kMotion, {{{1, 1}, {20, 40}}}, Point{1, 25});
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto p = pinned.select(s, seed);
    EXPECT_EQ((*p)[0], 1);
    EXPECT_TRUE(pinned.region.contains(*p));
  }
}

TEST(NormalCurrentSelector, DrawsAcrossTheSeamAreWrapped) {
  // Current 355 in [350, 10], sigma 18 degrees: draws past 360 come back as 0..10.
  const Fixture f(kCircle, {{{350, 10}}}, Point{355});
  const intervote::NormalCurrentSelector s(0.05, 1000);
  int past_seam = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const double h = (*f.select(s, seed))[0];
    EXPECT_GE(h, 0);
    EXPECT_LT(h, 360);
    EXPECT_TRUE((h >= 350 && h < 360) || h <= 10) << h;
    past_seam += h <= 10 ? 1 : 0;
  }
  EXPECT_GT(past_seam, 30);
}

TEST(NormalCurrentSelector, PerComponentCentresTheComponentsThatFit) {
  // The winner speed [1, 2] × heading [30, 150] after a slowed move: current (0.5, 40). Read as a
  // point the current action is outside, so both components are uniform (heading mean 90);
  // centred per component the heading is normal around 40 (sigma 0.1 × 360 = 36) cut to
  // [30, 150], mean 40 + 36 (φ(-10/36) - φ(110/36)) / (Φ(110/36) - Φ(-10/36)) = 62.5, and the
  // speed, whose current value is outside [1, 2], uniform (mean 1.5).
  const Fixture f(kMotion, {{{1, 2}, {30, 150}}}, Point{0.5, 40});
  const intervote::NormalCurrentSelector point(0.1, 1000), component(0.1, 1000, "component");
  const int n = 4000;
  double point_h = 0, comp_h = 0, comp_s = 0;
  for (int i = 0; i < n; ++i) {
    const auto a = f.select(point, static_cast<std::uint64_t>(i));
    const auto b = f.select(component, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(f.region.contains(*a));
    ASSERT_TRUE(f.region.contains(*b));
    point_h += (*a)[1];
    comp_h += (*b)[1];
    comp_s += (*b)[0];
  }
  EXPECT_NEAR(point_h / n, 90, 2);
  EXPECT_NEAR(comp_h / n, 62.5, 1.5);
  EXPECT_NEAR(comp_s / n, 1.5, 0.02);
  // A current action inside the region: both centrings agree draw for draw on a box.
  const Fixture inside(kMotion, {{{1, 2}, {30, 150}}}, Point{1.5, 40});
  for (std::uint64_t seed = 0; seed < 50; ++seed)
    EXPECT_EQ(inside.select(point, seed), inside.select(component, seed));
  // A region that is not one box: the draws are rejected until inside.
  const Fixture ring(kSquare, kRingBoxes, Point{5, 2});
  for (std::uint64_t seed = 0; seed < 100; ++seed)
    EXPECT_TRUE(ring.region.contains(*ring.select(component, seed)));
  EXPECT_THROW(intervote::NormalCurrentSelector(0.1, 10, "centroid"), intervote::InputError);
}

TEST(NormalCurrentSelector, ExhaustedBudgetFallsBackInsideTheRegion) {
  // sigma of 100 widths almost never lands in a thin box; budget 1.
  const Fixture f(kSquare, {{{1, 1.01}, {1, 1.01}}}, Point{1.005, 1.005});
  const intervote::NormalCurrentSelector s(100, 1);
  for (std::uint64_t seed = 0; seed < 50; ++seed)
    EXPECT_TRUE(f.region.contains(*f.select(s, seed)));
}

// ---- closest-current ----------------------------------------------------------------------------

TEST(ClosestCurrentSelector, InsideCurrentValueIsKept) {
  const Fixture f(kSquare, kRingBoxes, Point{1.25, 7.5});
  EXPECT_EQ(f.select(intervote::ClosestCurrentSelector{}), (Point{1.25, 7.5}));
  const Fixture edge(kSquare, kRingBoxes, Point{4, 5});  // on the hole's boundary
  EXPECT_EQ(edge.select(intervote::ClosestCurrentSelector{}), (Point{4, 5}));
}

TEST(ClosestCurrentSelector, OutsideCurrentValueGoesToTheNearestPoint) {
  // (5, 4.5) in the hole: (5,4) is 0.5 away, (4,4.5) and (6,4.5) 1 away, (5,6) 1.5 away.
  const Fixture f(kSquare, kRingBoxes, Point{5, 4.5});
  EXPECT_EQ(f.select(intervote::ClosestCurrentSelector{}), (Point{5, 4}));
  const Fixture box(kSquare, {{{0, 2}, {0, 4}}}, Point{3, 5});
  EXPECT_EQ(box.select(intervote::ClosestCurrentSelector{}), (Point{2, 4}));
}

TEST(ClosestCurrentSelector, GeodesicOnTheCircle) {
  const std::vector<Box> arc{{{350, 10}}};
  EXPECT_EQ(Fixture(kCircle, arc, Point{20}).select(intervote::ClosestCurrentSelector{}),
            (Point{10}));
  EXPECT_EQ(Fixture(kCircle, arc, Point{340}).select(intervote::ClosestCurrentSelector{}),
            (Point{350}));
  EXPECT_EQ(Fixture(kCircle, arc, Point{355}).select(intervote::ClosestCurrentSelector{}),
            (Point{355}));
  EXPECT_EQ(Fixture(kCircle, arc, Point{0}).select(intervote::ClosestCurrentSelector{}),
            (Point{0}));
}

TEST(ClosestCurrentSelector, WithoutCurrentValueIsTheMedian) {
  const Fixture f(kSquare, {{{0, 2}, {0, 4}}});
  EXPECT_EQ(f.select(intervote::ClosestCurrentSelector{}), (Point{1, 2}));
}

// ---- proposer -----------------------------------------------------------------------------------

TEST(ProposerSelector, NearestTheProposersPreferredPoint) {
  // The proposer wants x in [8,10] (midpoint 9), any y. With current (2,3): wish (9,3), nearest
  // point of [0,5] x [0,10] is (5,3). Without current: y from the hull median, 5.
  const Alternative own = Alternative::from_bounds(*kSquare, {{"x", {8, 10}}});
  const Fixture with(kSquare, {{{0, 5}, {0, 10}}}, Point{2, 3}, {own});
  EXPECT_EQ(with.select(intervote::ProposerSelector{}), (Point{5, 3}));
  const Fixture without(kSquare, {{{0, 5}, {0, 10}}}, std::nullopt, {own});
  EXPECT_EQ(without.select(intervote::ProposerSelector{}), (Point{5, 5}));
}

TEST(ProposerSelector, InsideWishIsKept) {
  const Alternative own = Alternative::from_bounds(*kSquare, {{"x", {1, 2}}, {"y", {7, 9}}});
  const Fixture f(kSquare, kRingBoxes, std::nullopt, {own});
  EXPECT_EQ(f.select(intervote::ProposerSelector{}), (Point{1.5, 8}));
}

TEST(ProposerSelector, NoProposalFallsBackToTheMedian) {
  const Fixture f(kSquare, {{{0, 2}, {0, 4}}});
  EXPECT_EQ(f.select(intervote::ProposerSelector{}), (Point{1, 2}));
}

// ---- registry -----------------------------------------------------------------------------------

TEST(RegistrySelectors, NamesAndErrors) {
  const intervote::Registry& registry = intervote::core_registry();
  for (const intervote::SelectorEntry& e : registry.selectors.entries()) {
    const auto s = registry.make_selector(e.name);
    EXPECT_EQ(s->name(), e.name);
    // Every selector gives a point of the ring.
    const Fixture f(kSquare, kRingBoxes, Point{5, 5},
                    {Alternative::from_bounds(*kSquare, {{"x", {4, 6}}, {"y", {4, 6}}})});
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const auto p = f.select(*s, seed);
      ASSERT_TRUE(p.has_value()) << e.name;
      EXPECT_TRUE(f.region.contains(*p)) << e.name;
    }
  }
  EXPECT_THROW(registry.make_selector("oracle"), intervote::InputError);
  EXPECT_THROW(registry.make_selector("normal-current", {{"sigma", 0.0}}), intervote::InputError);
  EXPECT_THROW(registry.make_selector("normal-current", {{"budget", std::int64_t{0}}}),
               intervote::InputError);
  EXPECT_THROW(intervote::NormalCurrentSelector(0.1, 0), intervote::InputError);
  EXPECT_THROW(intervote::ChebyshevSelector(0), intervote::InputError);
  // A selector describes itself by the parameters the registry builds it from.
  const auto n = registry.make_selector("normal-current", {{"sigma", 0.02}});
  EXPECT_EQ(n->parameters(), (intervote::Parameters{{"sigma", 0.02},
                                                    {"budget", std::int64_t{1000}},
                                                    {"centre", std::string("point")}}));
  EXPECT_THROW(registry.make_selector("normal-current", {{"centre", std::string("middle")}}),
               intervote::InputError);
}

}  // namespace

// ---- chebyshev ----------------------------------------------------------------------------------

namespace {

std::shared_ptr<const Domain> square10() {
  return std::make_shared<const Domain>(
      std::vector<intervote::Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});
}

intervote::RestrictionPtr forbid(const std::shared_ptr<const Domain>& d, Box b) {
  return std::make_shared<intervote::BoxRestriction>(d, std::move(b),
                                                     intervote::BoxRestriction::Mode::forbid);
}

// Forbids x0 > 7, known only through admits(): the default clearance probes it.
class RightWall final : public intervote::Restriction {
 public:
  std::string_view kind() const override { return "wall"; }
  intervote::RegionPtr apply(const intervote::RegionPtr& r) const override { return r; }
  bool admits(const Point& x) const override { return x[0] <= 7; }
  intervote::Verdict classify(const Box&) const override { return intervote::Verdict::boundary; }
};

}  // namespace

TEST(ChebyshevSelector, MidwayBetweenTwoForbiddenStrips) {
  const auto d = square10();
  // The region left between forbidden [0,4] and [9,10] along x is [4,9] x [0,10]: the deepest
  // points are x = 6.5, 2.5 from each strip (0.25 of the width); the centre comes first.
  Fixture f(d, {{{4, 9}, {0, 10}}});
  f.behaviors = {{"L", {}, {forbid(d, {{0, 4}, {0, 10}})}},
                 {"R", {}, {forbid(d, {{9, 10}, {0, 10}})}}};
  const auto p = f.select(intervote::ChebyshevSelector{});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, (Point{6.5, 5}));
}

TEST(ChebyshevSelector, AwayFromACornerObstacle) {
  const auto d = square10();
  // Forbid [0,5] x [0,5]; the region is the L-shaped rest. Over the grid of each of its two
  // boxes, the farthest candidate from the obstacle is the opposite corner (10, 10):
  // sqrt(0.5^2 + 0.5^2) away.
  Fixture f(d, {{{5, 10}, {0, 10}}, {{0, 5}, {5, 10}}});
  f.behaviors = {{"O", {}, {forbid(d, {{0, 5}, {0, 5}})}}};
  const auto p = f.select(intervote::ChebyshevSelector{});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, (Point{10, 10}));
  EXPECT_NEAR(intervote::clearance(*f.behaviors[0].restrictions[0], *d, *p), std::sqrt(0.5), 1e-12);
}

TEST(ChebyshevSelector, KeepBoxClearanceIsTheDistanceToItsNearestFace) {
  const auto d = square10();
  const intervote::BoxRestriction keep(d, {{2, 8}, {3, 8}}, intervote::BoxRestriction::Mode::keep);
  EXPECT_DOUBLE_EQ(keep.clearance(*d, {5, 5}), 0.2);  // 2 from y = 3
  EXPECT_DOUBLE_EQ(keep.clearance(*d, {1, 5}), 0.0);  // not admitted
}

TEST(ChebyshevSelector, DefaultClearanceProbesAdmits) {
  const auto d = square10();
  // From x0 = 5 the wall at 7 is 0.2 widths away; the other directions reach the domain edge.
  EXPECT_NEAR(intervote::clearance(RightWall{}, *d, {5, 5}), 0.2, 2e-3);
  EXPECT_EQ(intervote::clearance(RightWall{}, *d, {8, 5}), 0.0);
}

TEST(ChebyshevSelector, WithoutRestrictionsItIsTheMedian) {
  const auto d = square10();
  Fixture f(d, {{{2, 4}, {0, 10}}});
  EXPECT_EQ(*f.select(intervote::ChebyshevSelector{}), (Point{3, 5}));
}
