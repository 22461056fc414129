// Phase 1, propose (docs/design.md §1, §5): discrete midpoints, indifference replaced by the
// current value, the Joker's Cartesian product, and the median point of a region.

#include <gtest/gtest.h>

#include <memory>

#include "intervote/error.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/median.hpp"
#include "test_support.hpp"

namespace {

using intervote::Alternative;
using intervote::AlternativeForm;
using intervote::Behavior;
using intervote::Box;
using intervote::BoxRegion;
using intervote::Domain;
using intervote::Indifference;
using intervote::Point;

const auto kMotion = std::make_shared<const Domain>(
    std::vector<intervote::Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});

Behavior behaviour(const std::string& name,
                   const std::vector<std::pair<std::string, intervote::Interval>>& bounds) {
  return {name, {Alternative::from_bounds(*kMotion, bounds)}, {}};
}

TEST(Propose, IntervalsAsGiven) {
  const std::vector<Behavior> bs{behaviour("fast", {{"speed", {1, 3}}}),
                                 behaviour("goal", {{"speed", {1, 1}}, {"heading", {350, 10}}})};
  const auto p = intervote::propose(*kMotion, bs, AlternativeForm::intervals, Indifference::domain,
                                    std::nullopt);
  ASSERT_EQ(p.candidates.size(), 2u);
  EXPECT_EQ(p.candidates[0].box, (Box{{1, 3}, {0, 360}}));  // indifference: the whole domain
  EXPECT_EQ(p.candidates[1].box, (Box{{1, 1}, {350, 10}}));
  EXPECT_EQ(p.candidates[1].behavior, 1u);
  EXPECT_EQ(p.candidates[1].proposal, 0u);
  ASSERT_EQ(p.preferred.size(), 2u);
  EXPECT_TRUE(p.preferred[0][0].indifferent[1]);
  EXPECT_FALSE(p.preferred[0][0].indifferent[0]);
}

TEST(Propose, DiscreteTakesMidpoints) {
  const std::vector<Behavior> bs{behaviour("a", {{"speed", {1, 3}}, {"heading", {350, 10}}}),
                                 behaviour("b", {{"speed", {0, 1}}, {"heading", {90, 180}}}),
                                 behaviour("c", {{"speed", {2, 3}}})};
  const auto p = intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::domain,
                                    std::nullopt);
  ASSERT_EQ(p.candidates.size(), 3u);
  EXPECT_EQ(p.candidates[0].box, (Box{{2, 2}, {0, 0}}));  // the midpoint of [350,10] is 0
  EXPECT_EQ(p.candidates[1].box, (Box{{0.5, 0.5}, {135, 135}}));
  // Indifference stays the whole component (and stays indifferent).
  EXPECT_EQ(p.candidates[2].box, (Box{{2.5, 2.5}, {0, 360}}));
  EXPECT_TRUE(p.preferred[2][0].indifferent[1]);
  EXPECT_EQ(p.preferred[0][0].box, (Box{{2, 2}, {0, 0}}));
}

TEST(Propose, IndifferenceBecomesTheCurrentValue) {
  const std::vector<Behavior> bs{behaviour("fast", {{"speed", {1, 3}}}),
                                 behaviour("turn", {{"heading", {20, 40}}})};
  const Point current{1.5, 90};
  const auto p =
      intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::current, current);
  ASSERT_EQ(p.candidates.size(), 2u);
  EXPECT_EQ(p.candidates[0].box, (Box{{2, 2}, {90, 90}}));
  EXPECT_EQ(p.candidates[1].box, (Box{{1.5, 1.5}, {30, 30}}));
  // The behaviour now prefers the current value: no longer indifferent.
  EXPECT_FALSE(p.preferred[0][0].indifferent[1]);
  EXPECT_FALSE(p.preferred[1][0].indifferent[0]);
  EXPECT_EQ(p.preferred[0][0].box[1], (intervote::Interval{90, 90}));
  // Intervals keep their width; only the indifference is replaced.
  const auto q =
      intervote::propose(*kMotion, bs, AlternativeForm::intervals, Indifference::current, current);
  EXPECT_EQ(q.candidates[0].box, (Box{{1, 3}, {90, 90}}));
}

TEST(Propose, CurrentValueAtTheSeamIsStoredOnTheCircle) {
  // 360 is the point 0 of the heading circle; an arc is stored with lo in [0, 360), as
  // make_interval stores [360, 360].
  const std::vector<Behavior> bs{behaviour("fast", {{"speed", {1, 3}}})};
  EXPECT_EQ(intervote::make_interval((*kMotion)[1], 360, 360, true, "f"),
            (intervote::Interval{0, 0}));
  for (Indifference ind : {Indifference::current, Indifference::joker}) {
    const auto p =
        intervote::propose(*kMotion, bs, AlternativeForm::discrete, ind, Point{1.5, 360});
    ASSERT_EQ(p.candidates.size(), 1u);
    EXPECT_EQ(p.candidates[0].box, (Box{{2, 2}, {0, 0}}));
    EXPECT_NO_THROW(intervote::check_box(*kMotion, p.candidates[0].box, true, "candidate"));
  }
}

TEST(Propose, CurrentIndifferenceNeedsACurrentValue) {
  const std::vector<Behavior> bs{behaviour("fast", {{"speed", {1, 3}}})};
  EXPECT_THROW(intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::current,
                                  std::nullopt),
               intervote::InputError);
}

TEST(Propose, JokerTakesTheCartesianProductInAscendingOrder) {
  // speed values given: 2 (a), 1 (b); heading values given: 30 (b), 10 (c).
  const std::vector<Behavior> bs{behaviour("a", {{"speed", {2, 2}}}),
                                 behaviour("b", {{"speed", {1, 1}}, {"heading", {30, 30}}}),
                                 behaviour("c", {{"heading", {10, 10}}})};
  const auto p = intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::joker,
                                    std::nullopt);
  ASSERT_EQ(p.candidates.size(), 5u);
  // a: speed 2 with each heading 10, 30.
  EXPECT_EQ(p.candidates[0].box, (Box{{2, 2}, {10, 10}}));
  EXPECT_EQ(p.candidates[1].box, (Box{{2, 2}, {30, 30}}));
  // b: no joker.
  EXPECT_EQ(p.candidates[2].box, (Box{{1, 1}, {30, 30}}));
  // c: each speed 1, 2 with heading 10.
  EXPECT_EQ(p.candidates[3].box, (Box{{1, 1}, {10, 10}}));
  EXPECT_EQ(p.candidates[4].box, (Box{{2, 2}, {10, 10}}));
  for (std::size_t i : {0u, 1u})
    EXPECT_EQ(p.candidates[i].behavior, 0u);
  EXPECT_EQ(p.candidates[2].behavior, 1u);
  for (std::size_t i : {3u, 4u})
    EXPECT_EQ(p.candidates[i].behavior, 2u);
  for (const auto& c : p.candidates)
    EXPECT_EQ(c.proposal, 0u);
  // The Joker's own preference stays indifferent on the completed component.
  EXPECT_TRUE(p.preferred[0][0].indifferent[1]);
}

TEST(Propose, JokerProductOverTwoComponentsAndDuplicates) {
  // Values given: speed {1, 2} (2 twice), heading {10, 30}; "any" is completed on both.
  const std::vector<Behavior> bs{behaviour("a", {{"speed", {2, 2}}, {"heading", {30, 30}}}),
                                 behaviour("b", {{"speed", {1, 1}}, {"heading", {10, 10}}}),
                                 behaviour("c", {{"speed", {2, 2}}, {"heading", {30, 30}}}),
                                 {"any", {Alternative::any(*kMotion)}, {}}};
  const auto p = intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::joker,
                                    std::nullopt);
  ASSERT_EQ(p.candidates.size(), 3u + 4u);
  EXPECT_EQ(p.candidates[3].box, (Box{{1, 1}, {10, 10}}));
  EXPECT_EQ(p.candidates[4].box, (Box{{1, 1}, {30, 30}}));
  EXPECT_EQ(p.candidates[5].box, (Box{{2, 2}, {10, 10}}));
  EXPECT_EQ(p.candidates[6].box, (Box{{2, 2}, {30, 30}}));
}

TEST(Propose, JokerWithNoValueOnAComponent) {
  // Nobody gives a heading: the current value, or else the component's midpoint.
  const std::vector<Behavior> bs{behaviour("a", {{"speed", {2, 2}}})};
  auto p = intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::joker,
                              Point{1, 45});
  ASSERT_EQ(p.candidates.size(), 1u);
  EXPECT_EQ(p.candidates[0].box, (Box{{2, 2}, {45, 45}}));
  p = intervote::propose(*kMotion, bs, AlternativeForm::discrete, Indifference::joker,
                         std::nullopt);
  EXPECT_EQ(p.candidates[0].box, (Box{{2, 2}, {180, 180}}));
}

TEST(Propose, BehaviourWithoutProposalStillHasAPreferenceList) {
  const std::vector<Behavior> bs{{"watcher", {}, {}}, behaviour("a", {{"speed", {2, 2}}})};
  const auto p = intervote::propose(*kMotion, bs, AlternativeForm::intervals, Indifference::domain,
                                    std::nullopt);
  ASSERT_EQ(p.preferred.size(), 2u);
  EXPECT_TRUE(p.preferred[0].empty());
  ASSERT_EQ(p.candidates.size(), 1u);
  EXPECT_EQ(p.candidates[0].behavior, 1u);
}

// ---- median_point -------------------------------------------------------------------------------

TEST(MedianPoint, OfABoxAndOfAnArc) {
  BoxRegion box(kMotion, Box{{1, 2}, {350, 10}});
  EXPECT_EQ(intervote::median_point(box), (Point{1.5, 0}));
}

TEST(MedianPoint, RepairedIntoARing) {
  const auto square = std::make_shared<const Domain>(
      std::vector<intervote::Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});
  BoxRegion ring(
      square,
      std::vector<Box>{{{0, 4}, {0, 10}}, {{6, 10}, {0, 10}}, {{4, 6}, {0, 4}}, {{4, 6}, {6, 10}}});
  ASSERT_FALSE(ring.contains({5, 5}));  // the hull's median is in the hole
  const auto m = intervote::median_point(ring);
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(ring.contains(*m));
  // The nearest points of the ring to (5,5) are the middles of the hole's sides, 1 away
  // (0.1 normalised).
  EXPECT_NEAR(intervote::normalized_distance(*square, *m, {5, 5}), 0.1, 1e-12);
}

TEST(MedianPoint, EmptyRegionHasNone) {
  BoxRegion empty(kMotion, std::vector<Box>{});
  EXPECT_FALSE(intervote::median_point(empty).has_value());
}

}  // namespace
