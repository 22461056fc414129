// The "where" restriction kind in scenario files.

#include <string>

#include <gtest/gtest.h>

#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/nlopt/scenario.hpp"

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
