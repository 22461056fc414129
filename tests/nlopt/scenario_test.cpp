// The "where" restriction kind in scenario files.

#include <string>

#include <gtest/gtest.h>

#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/nlopt/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace {

using intervote::InputError;
using intervote::Point;
using intervote::ScenarioReader;

std::string scenario(const std::string& restriction) {
  return R"({
    "domain": [{"name": "speed", "min": 0, "max": 20},
               {"name": "heading", "min": 0, "max": 360, "circular": true}],
    "behaviors": [
      {"name": "Go", "propose": {"speed": [0, 20]},
       "restrict": [{"keep": {"box": {"speed": [0, 15]}}}, )" +
         restriction + R"(]}
    ]
  })";
}

ScenarioReader reader() {
  intervote::Registry r = intervote::core_registry();
  intervote::nlopt::register_kinds(r);
  return ScenarioReader(std::move(r));
}

TEST(ScenarioWhere, ReadsAPredicateRestriction) {
  const auto s =
      reader().parse(scenario(R"({"keep": {"where": "speed * tan(heading * _pi / 180) < 10"}})"));
  ASSERT_EQ(s.behaviors.size(), 1u);
  ASSERT_EQ(s.behaviors[0].restrictions.size(), 2u);
  const auto& r = s.behaviors[0].restrictions[1];
  EXPECT_EQ(r->kind(), "nonlinear");
  EXPECT_TRUE(r->admits(Point{5, 30}));
  EXPECT_FALSE(r->admits(Point{20, 45}));
  const auto f = reader().parse(scenario(R"({"forbid": {"where": "speed > 12"}})"));
  EXPECT_TRUE(f.behaviors[0].restrictions[1]->admits(Point{5, 0}));
  EXPECT_FALSE(f.behaviors[0].restrictions[1]->admits(Point{13, 0}));
}

std::string error_of(const std::string& restriction, std::string* field) {
  try {
    reader().parse(scenario(restriction));
  } catch (const InputError& e) {
    *field = e.field();
    return e.what();
  }
  return "no error";
}

TEST(ScenarioWhere, ErrorsNameTheField) {
  std::string field;
  std::string m = error_of(R"({"keep": {"where": "sped * tan(heading) < 10"}})", &field);
  EXPECT_EQ(field, "behaviors[0].restrict[1].keep.where");
  EXPECT_NE(m.find("unknown variable 'sped'"), std::string::npos);
  m = error_of(R"({"keep": {"where": "speed * (tan(heading) < 10"}})", &field);
  EXPECT_EQ(field, "behaviors[0].restrict[1].keep.where");
  EXPECT_NE(m.find("')' expected at column 27"), std::string::npos);
  m = error_of(R"({"forbid": {"where": 3}})", &field);
  EXPECT_EQ(field, "behaviors[0].restrict[1].forbid.where");
  m = error_of(R"({"forbid": {"where": "speed + 1"}})", &field);
  EXPECT_EQ(field, "behaviors[0].restrict[1].forbid.where");
  EXPECT_NE(m.find("expected a predicate"), std::string::npos);
  // Without the solver the kind is unknown.
  try {
    ScenarioReader().parse(scenario(R"({"keep": {"where": "speed < 1"}})"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "behaviors[0].restrict[1].keep.where");
  }
}

}  // namespace

namespace {

// A paving's agenda entry prints its inner hull (the hull of what is proved) when it is smaller
// than the outer hull the vote ranks. speed^2 + ((heading - 180) /
// 18)^2 <= 25 kept from speed [0, 20] x heading [0, 360): a disc of radius 5 in speed, 90 in
// heading around (0, 180); its boundary cells leave the outer hull wider than the proved part.
TEST(ScenarioWhere, APavedEntryPrintsItsInnerHull) {
  const auto s = reader().parse(R"({
    "domain": [{"name": "speed", "min": 0, "max": 20},
               {"name": "heading", "min": 0, "max": 360, "circular": true}],
    "behaviors": [
      {"name": "Go", "propose": {"speed": [0, 20]},
       "restrict": [{"keep": {"where": "speed^2 + ((heading - 180) / 18)^2 <= 25"}}]},
      {"name": "Turn", "propose": {"heading": [0, 90]}}
    ]
  })");
  const intervote::ActionSelector selector(s.domain, s.options);
  const auto out = intervote::to_json(s, selector.decide(s.behaviors, s.current));
  bool paved = false;
  for (const auto& item : out["agenda"]) {
    if (item["from"] != "Go") continue;  // Turn's entry is the point (0, 90): nothing to tell
    ASSERT_EQ(item["kind"], "paved");
    paved = true;
    ASSERT_TRUE(item.contains("inner_hull")) << item.dump();
    const auto& outer = item["hull"];
    const auto& inner = item["inner_hull"];
    // The disc's hull is speed [0, 5] x heading [90, 270]: the outer hull holds it, the inner
    // lies within both.
    EXPECT_LE(outer["speed"][0].get<double>(), 0.0);
    EXPECT_GE(outer["speed"][1].get<double>(), 5.0);
    EXPECT_LE(outer["heading"][0].get<double>(), 90.0);
    EXPECT_GE(outer["heading"][1].get<double>(), 270.0);
    for (const char* c : {"speed", "heading"}) {
      EXPECT_GE(inner[c][0].get<double>(), outer[c][0].get<double>()) << c;
      EXPECT_LE(inner[c][1].get<double>(), outer[c][1].get<double>()) << c;
    }
    EXPECT_LE(inner["speed"][1].get<double>(), 5.0);
    EXPECT_GE(inner["heading"][0].get<double>(), 90.0);
    EXPECT_LE(inner["heading"][1].get<double>(), 270.0);
  }
  EXPECT_TRUE(paved);
}

}  // namespace

// Fuzzing finding (fuzz_decide, seed 8081): a paving whose cell's upper bound, unrolled as
// lo + width, rounded above itself split the cell on that bound, one half the whole cell, and
// looped without end. The cell [0.5, 1] x [-sqrt(3)/2, 0.75] of the keep-disc paving, cut by
// y > x, met it. Now the decision ends, and its region is the disc's part below y = x within
// the proposal: checked at points on either side of each bound.
TEST(ScenarioWhere, APavingSplitsOnlyStrictlyInsideACell) {
  const auto s = reader().parse(R"({
    "domain": [{"name": "x", "min": -4, "max": 2}, {"name": "y", "min": -2, "max": 9}],
    "behaviors": [
      {"name": "A", "propose": {"x": [0, 1], "y": [-1, 2]},
       "restrict": [{"keep": {"where": "x^2 + y^2 <= 1"}}]},
      {"name": "B", "restrict": [{"forbid": {"where": "y > x"}}]}]})");
  const intervote::ActionSelector selector(s.domain, s.options);
  const intervote::Decision d = selector.decide(s.behaviors, s.current, 1);
  ASSERT_EQ(d.agenda.size(), 1u);
  const intervote::Region& r = *d.agenda[0].region;
  EXPECT_TRUE(r.contains(Point{0.5, 0}));
  EXPECT_TRUE(r.contains(Point{0.6, -0.7}));
  EXPECT_FALSE(r.contains(Point{0.2, 0.5}));    // above y = x
  EXPECT_FALSE(r.contains(Point{0.9, -0.6}));   // outside the disc
  EXPECT_FALSE(r.contains(Point{-0.1, -0.5}));  // left of the proposal
  ASSERT_TRUE(d.action.has_value());
  EXPECT_LE((*d.action)[1], (*d.action)[0]);
  EXPECT_LE((*d.action)[0] * (*d.action)[0] + (*d.action)[1] * (*d.action)[1], 1.0);
}
