// The non-voting baselines, each on a hand-computed case, and the property they share with the
// vote: every action they return is admitted by every restriction.
#include <gtest/gtest.h>

#include <cmath>

#include "intervote/arbiter/arbiters.hpp"
#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace {

using namespace intervote;
using Mode = BoxRestriction::Mode;

std::shared_ptr<const Domain> line() {
  return std::make_shared<const Domain>(std::vector<Component>{{"x", 0, 10, false}});
}
std::shared_ptr<const Domain> motion() {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
}

Behavior wants(const Domain& d, std::string name,
               const std::vector<std::pair<std::string, Interval>>& bounds) {
  return {std::move(name), {Alternative::from_bounds(d, bounds)}, {}};
}

// Wishes (2, 350) and (6, 10): the mean speed 4, the mean heading 0 (the vector sum of 350 and
// 10 degrees). Forbidding speeds [3.5, 5] moves it to the nearest admitted speed, 3.5.
TEST(Baselines, FusionAveragesTheWishes) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, 10, false}, {"heading", 0, 360, true}});
  std::vector<Behavior> b{wants(*d, "A", {{"x", {2, 2}}, {"heading", {350, 350}}}),
                          wants(*d, "B", {{"x", {6, 6}}, {"heading", {10, 10}}})};
  const auto x = FusionArbiter{}.decide(d, b, std::nullopt);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR((*x)[0], 4.0, 1e-12);
  EXPECT_NEAR(std::min((*x)[1], 360 - (*x)[1]), 0.0, 1e-9);
  b[1].restrictions.push_back(BoxRestriction::from_bounds(d, {{"x", {3.5, 5}}}, Mode::forbid));
  const auto y = FusionArbiter{}.decide(d, b, std::nullopt);
  ASSERT_TRUE(y.has_value());
  EXPECT_DOUBLE_EQ((*y)[0], 3.5);
}

// Avoidance first: [0, 4], then GoFast narrows to [3, 4] (median 3.5); a GoFast wish that would
// leave nothing ([6, 10]) is subsumed (median of [0, 4]: 2).
TEST(Baselines, PriorityNarrowsInOrder) {
  const auto d = line();
  const PriorityArbiter avoid_first({"Avoid", "GoFast"});
  const std::vector<Behavior> b{wants(*d, "GoFast", {{"x", {3, 10}}}),
                                wants(*d, "AvoidObstacle#1", {{"x", {0, 4}}})};
  EXPECT_EQ(avoid_first.decide(d, b, std::nullopt), (Point{3.5}));
  const std::vector<Behavior> c{wants(*d, "GoFast", {{"x", {6, 10}}}),
                                wants(*d, "AvoidObstacle#1", {{"x", {0, 4}}})};
  EXPECT_EQ(avoid_first.decide(d, c, std::nullopt), (Point{2}));
  // Another order: speed first; without one, input order (GoFast first here too).
  EXPECT_EQ(PriorityArbiter({"GoFast"}).decide(d, c, std::nullopt), (Point{8}));
  EXPECT_EQ(PriorityArbiter{}.decide(d, c, std::nullopt), (Point{8}));
  EXPECT_THROW(PriorityArbiter({""}), InputError);
}

// 32 heading slots (11.25 degrees): the wish 90 is slot 8; headings [80, 100] forbidden make it
// dangerous, and of the open slots 7 (78.75) and 9 (101.25), equally interesting, the first wins;
// its neighbour 8 is masked, so there is no parabola refinement.
TEST(Baselines, ContextSteeringMasksDangerousSlots) {
  const auto d = motion();
  std::vector<Behavior> b{wants(*d, "A", {{"speed", {1, 1}}, {"heading", {90, 90}}})};
  EXPECT_EQ(ContextSteeringArbiter{}.decide(d, b, std::nullopt), (Point{1, 90}));
  b[0].restrictions.push_back(
      BoxRestriction::from_bounds(d, {{"heading", {80, 100}}}, Mode::forbid));
  EXPECT_EQ(ContextSteeringArbiter{}.decide(d, b, std::nullopt), (Point{1, 78.75}));
}

// 32 arcs of 0.3125 on [0, 10], centres 0.15625 + 0.3125 s; tents of 4 arcs around the wishes 2
// and 2.5: arcs 6 (2.03125) and 7 (2.34375) both total 1.6, the first wins. Forbidding
// [1.9, 2.2] vetoes arc 6: arc 7.
TEST(Baselines, DamnSumsVotesOverArcs) {
  const auto d = line();
  std::vector<Behavior> b{wants(*d, "A", {{"x", {2, 2}}}), wants(*d, "B", {{"x", {2.5, 2.5}}})};
  EXPECT_EQ(DamnArbiter{}.decide(d, b, std::nullopt), (Point{2.03125}));
  b[1].restrictions.push_back(BoxRestriction::from_bounds(d, {{"x", {1.9, 2.2}}}, Mode::forbid));
  EXPECT_EQ(DamnArbiter{}.decide(d, b, std::nullopt), (Point{2.34375}));
}

// Every action admitted by every restriction; nothing admitted: no action.
TEST(Baselines, ActionsAreAdmittedAndLockedWhenNothingIs) {
  const auto d = motion();
  Rng rng(3);
  int actions = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Behavior> b;
    std::vector<RestrictionPtr> all;
    for (std::size_t k = 0, n = 1 + rng.index(4); k < n; ++k) {
      const double s = rng.uniform(0, 2.5), h = rng.uniform(0, 360);
      std::string name = "B";
      name += std::to_string(k);
      if (k == 0) name = "AvoidObstacle#1";  // first for the priority baseline
      b.push_back(
          wants(*d, name, {{"speed", {s, s + 0.5}}, {"heading", {h, std::fmod(h + 40, 360)}}}));
      if (rng.uniform() < 0.6) {
        const double fs = rng.uniform(0, 2.5), fh = rng.uniform(0, 360);
        b.back().restrictions.push_back(BoxRestriction::from_bounds(
            d, {{"speed", {fs, fs + 1}}, {"heading", {fh, std::fmod(fh + 90, 360)}}},
            Mode::forbid));
        all.push_back(b.back().restrictions.back());
      }
    }
    for (const ArbiterEntry& e : core_registry().arbiters.entries()) {
      const std::string& name = e.name;
      const auto x = core_registry().make_arbiter(name)->decide(d, b, Point{1, 0});
      ASSERT_TRUE(x.has_value()) << name;  // forbidding boxes never covers the whole domain
      ++actions;
      for (const RestrictionPtr& r : all)
        EXPECT_TRUE(r->admits(*x)) << name << " trial " << trial;
    }
  }
  EXPECT_EQ(actions, 800);
  const std::vector<Behavior> none{
      {"A",
       {},
       {BoxRestriction::from_bounds(d, {{"speed", {0, 3}}}, Mode::keep),
        BoxRestriction::from_bounds(d, {{"speed", {-1, 4}}}, Mode::forbid)}}};
  for (const ArbiterEntry& e : core_registry().arbiters.entries())
    EXPECT_FALSE(core_registry().make_arbiter(e.name)->decide(d, none, std::nullopt).has_value())
        << e.name;
}

// In a scenario: "baseline" replaces the vote, and the output says which.
TEST(Baselines, FromAScenario) {
  const Scenario s = ScenarioReader{}.parse(R"({
    "domain": [{"name": "x", "min": 0, "max": 10}],
    "baseline": "fusion",
    "behaviors": [{"name": "A", "propose": {"x": 2}}, {"name": "B", "propose": {"x": 6}}]})");
  const Decision dec = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  ASSERT_TRUE(dec.action.has_value());
  EXPECT_DOUBLE_EQ((*dec.action)[0], 4.0);
  EXPECT_TRUE(dec.agenda.empty());
  EXPECT_EQ(to_json(s, dec)["baseline"], "fusion");
  EXPECT_THROW(ScenarioReader{}.parse(R"({"domain": [{"name": "x", "min": 0, "max": 1}],
      "baseline": "potential", "behaviors": []})"),
               InputError);
}

// A baseline's parameters in a scenario: {"name", parameters}; priority's order and the others'
// constructor checks, errors naming the key.
TEST(Baselines, ParametersFromAScenario) {
  const std::string head = R"({"domain": [{"name": "x", "min": 0, "max": 10}],
    "behaviors": [{"name": "GoFast", "propose": {"x": [6, 10]}},
                  {"name": "Avoid", "propose": {"x": [0, 4]}}], "baseline": )";
  auto decide = [&](const std::string& baseline) {
    const Scenario s = ScenarioReader{}.parse(head + baseline + "}");
    return ActionSelector(s.domain, s.options).decide(s.behaviors, s.current).action;
  };
  EXPECT_EQ(decide(R"("priority")"), (Point{8}));  // input order: GoFast first
  EXPECT_EQ(decide(R"({"name": "priority", "order": ["Avoid"]})"), (Point{2}));
  const Scenario s = ScenarioReader{}.parse(head + R"({"name": "damn", "slots": 64})" + "}");
  EXPECT_EQ(s.options.baseline->parameters(),
            (Parameters{{"slots", std::int64_t{64}}, {"spread", 4.0}}));
  auto error = [&](const std::string& baseline) {
    try {
      ScenarioReader{}.parse(head + baseline + "}");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"({"name": "damn", "slots": 1})"), "baseline.slots: must be in [2, 1e6]");
  EXPECT_EQ(error(R"({"name": "priority", "order": [""]})"),
            "baseline.order: entries must not be empty");
  EXPECT_EQ(error(R"({"name": "priority", "order": "Avoid"})"),
            "baseline.order: expected an array, got string");
  EXPECT_EQ(error(R"({"name": "fusion", "slot": 3})"),
            "baseline.slot: unknown key (expected one of: name, order, slots, spread)");
  EXPECT_EQ(error(R"("potential")"),
            "baseline: unknown baseline 'potential' (priority, fusion, context-steering, damn)");
}

}  // namespace
