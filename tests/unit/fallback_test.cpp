// The empty-agenda fallback: keep every hard restriction, minimise the worst weighted violation
// of the soft ones.
#include <gtest/gtest.h>

#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/select/fallback.hpp"

namespace {

using namespace intervote;
using Mode = BoxRestriction::Mode;

std::shared_ptr<const Domain> line() {
  return std::make_shared<const Domain>(std::vector<Component>{{"x", 0, 10, false}});
}

// Soft forbids [0, 6] (weight 1) and [4, 10] (weight 3) remove everything A proposes. Inside
// [0, 6] the violation is (6 - x) / 10, inside [4, 10] it is (x - 4) / 10: the worst weighted
// violation max((6 - x) / 10, 3 (x - 4) / 10) is least where they meet, x = 4.5 (cost 0.15).
TEST(Fallback, MinimisesTheWorstWeightedViolation) {
  const auto d = line();
  Behavior a{"A", {Alternative::from_bounds(*d, {{"x", {0, 10}}})}, {}};
  Behavior b{"B",
             {},
             {BoxRestriction::from_bounds(d, {{"x", {0, 6}}}, Mode::forbid),
              BoxRestriction::from_bounds(d, {{"x", {4, 10}}}, Mode::forbid)},
             {1.0, 3.0}};
  const std::vector<Behavior> behaviors{a, b};
  const auto x = fallback_point(d, behaviors, std::nullopt);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR((*x)[0], 4.5, 1e-9);

  Options o;
  o.vote.tiebreak = TieBreak::first;
  const Decision locked = ActionSelector(d, o).decide(behaviors);
  EXPECT_TRUE(locked.agenda.empty());
  EXPECT_FALSE(locked.action.has_value());  // the paper: locked
  EXPECT_FALSE(locked.fallback);
  o.fallback = true;
  const Decision fb = ActionSelector(d, o).decide(behaviors);
  ASSERT_TRUE(fb.action.has_value());
  EXPECT_TRUE(fb.fallback);
  EXPECT_NEAR((*fb.action)[0], 4.5, 1e-9);
}

// A hard restriction is kept: with [0, 1] forbidden hard and [1, 3] soft, speed 1 is the best
// (on the soft box's boundary: no violation); at every heading alike, the one nearest the current
// action wins.
TEST(Fallback, KeepsTheHardRestrictions) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  Behavior a{"A", {Alternative::from_bounds(*d, {{"speed", {2, 3}}})}, {}};
  Behavior b{"B",
             {},
             {BoxRestriction::from_bounds(d, {{"speed", {0, 1}}}, Mode::forbid),
              BoxRestriction::from_bounds(d, {{"speed", {1, 3}}}, Mode::forbid)},
             {0.0, 1.0}};
  const auto x = fallback_point(d, {a, b}, Point{2, 90});
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(*x, (Point{1, 90}));
  // Only hard restrictions, leaving nothing: no fallback.
  b.soft = {0.0, 0.0};
  EXPECT_FALSE(fallback_point(d, {a, b}, Point{2, 90}).has_value());
}

// In a scenario: "fallback": true and a restriction's "soft" weight; the output says so.
TEST(Fallback, FromAScenario) {
  const char* text = R"({
    "domain": [{"name": "x", "min": 0, "max": 10}],
    "fallback": true,
    "behaviors": [
      {"name": "A", "propose": {"x": [0, 10]}},
      {"name": "B", "restrict": [{"forbid": {"box": {"x": [0, 6]}}, "soft": 1},
                                 {"forbid": {"box": {"x": [4, 10]}}, "soft": 3}]}]})";
  const Scenario s = ScenarioReader{}.parse(text);
  ASSERT_EQ(s.behaviors[1].soft, (std::vector<double>{1, 3}));
  const Decision dec = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  ASSERT_TRUE(dec.fallback);
  EXPECT_NEAR((*dec.action)[0], 4.5, 1e-9);
  const auto j = to_json(s, dec);
  EXPECT_EQ(j["fallback"], true);
  EXPECT_THROW(ScenarioReader{}.parse(R"({"domain": [{"name": "x", "min": 0, "max": 1}],
      "behaviors": [{"name": "B", "restrict": [{"forbid": {"box": {"x": [0, 1]}}, "soft": 0}]}]})"),
               InputError);
  EXPECT_THROW(ScenarioReader{}.parse(R"({"domain": [{"name": "x", "min": 0, "max": 1}],
      "behaviors": [{"name": "B", "restrict": [{"forbid": {"box": {"x": [0, 1]}}, "hard": 1}]}]})"),
               InputError);
}

// The default violation (axis probing) against BoxRestriction's exact one.
TEST(Fallback, ViolationOfABox) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});
  const auto keep = BoxRestriction::from_bounds(d, {{"x", {2, 4}}, {"y", {2, 4}}}, Mode::keep);
  EXPECT_DOUBLE_EQ(keep->violation(*d, {3, 3}), 0.0);
  EXPECT_DOUBLE_EQ(keep->violation(*d, {7, 8}), 0.5);  // (0.3, 0.4) from the corner (4, 4)
  const auto forbid = BoxRestriction::from_bounds(d, {{"x", {2, 8}}}, Mode::forbid);
  EXPECT_DOUBLE_EQ(forbid->violation(*d, {3, 5}), 0.1);  // out through x = 2
  EXPECT_DOUBLE_EQ(forbid->violation(*d, {9, 5}), 0.0);
  // The generic probe finds the same along an axis (within its bisection).
  EXPECT_NEAR(probed_violation(*forbid, *d, {3, 5}), 0.1, 1e-6);
  EXPECT_NEAR(probed_violation(*keep, *d, {7, 3}), 0.3, 1e-6);
}

}  // namespace
