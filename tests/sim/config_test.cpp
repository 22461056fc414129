// The simulator's configuration and methods as JSON: defaults, round trips, and errors that name
// the offending field.

#include <gtest/gtest.h>

#include <string>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/sim/behaviors.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/method.hpp"

namespace {

using intervote::InputError;
using intervote::sim::Method;
using intervote::sim::read_method;
using intervote::sim::read_methods;
using intervote::sim::read_sim_config;
using intervote::sim::SimConfig;
using nlohmann::json;

// The field an InputError names, or "" when none is thrown.
template <class F>
std::string error_field(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

std::string config_error(const char* text, const std::string& prefix = "") {
  return error_field([&] { read_sim_config(json::parse(text), prefix); });
}

std::string methods_error(const char* text) {
  return error_field([&] { read_methods(json::parse(text)); });
}

TEST(sim_config, DefaultsAreThePapersSetup) {
  const SimConfig c;
  EXPECT_EQ(c.width, 21);
  EXPECT_EQ(c.height, 21);
  EXPECT_EQ(c.obstacle_count(), 110u);  // round(0.25 × 441)
  EXPECT_EQ(c.free_cells(), 441u - 110u - 2u);
  EXPECT_EQ(c.start_cell(), (intervote::sim::Cell{0, 0}));
  EXPECT_EQ(c.target_cell(), (intervote::sim::Cell{20, 20}));
  EXPECT_EQ(c.step_limit, 200u);
  EXPECT_EQ(c.speed_max, 3);
  EXPECT_EQ(c.perception_radius, 2);
  EXPECT_EQ(c.wished_speed, 1);
  EXPECT_NO_THROW(intervote::sim::validate(c));
  const auto j = to_json(c);
  EXPECT_EQ(j.at("start_speed"), 1.0);
  EXPECT_DOUBLE_EQ(j.at("start_heading").get<double>(), 45);
  // The target follows the size unless given.
  SimConfig big;
  big.width = 31;
  EXPECT_EQ(big.target_cell(), (intervote::sim::Cell{30, 20}));
}

TEST(sim_config, ReadsEveryKeyAndRoundTrips) {
  const SimConfig c = read_sim_config(json::parse(R"({
    "width": 15, "height": 11, "obstacle_share": 0.2, "start": {"x": 1, "y": 2},
    "target": {"x": 13, "y": 9}, "step_limit": 150, "speed_max": 2.5, "perception_radius": 3,
    "edge": "obstacle", "wished_speed": 1.5, "start_speed": 0, "start_heading": 90,
    "goal_tolerance": 0, "inertia_heading_tolerance": 2, "inertia_speed_tolerance": 0.2,
    "avoid_margin": 1, "avoid_speed": "current"})"));
  EXPECT_EQ(c.width, 15);
  EXPECT_EQ(c.height, 11);
  EXPECT_EQ(c.obstacle_count(), 33u);  // round(0.2 × 165)
  EXPECT_EQ(c.start_cell(), (intervote::sim::Cell{1, 2}));
  EXPECT_EQ(c.target_cell(), (intervote::sim::Cell{13, 9}));
  EXPECT_EQ(c.step_limit, 150u);
  EXPECT_EQ(c.speed_max, 2.5);
  EXPECT_EQ(c.perception_radius, 3);
  EXPECT_EQ(c.edge, intervote::sim::Edge::obstacle);
  EXPECT_EQ(c.wished_speed, 1.5);
  EXPECT_EQ(c.start_speed, 0.0);
  EXPECT_EQ(c.start_heading, 90.0);
  EXPECT_EQ(c.goal_tolerance, 0);
  EXPECT_EQ(c.inertia_heading_tolerance, 2);
  EXPECT_EQ(c.inertia_speed_tolerance, 0.2);
  EXPECT_EQ(c.avoid_margin, 1);
  EXPECT_EQ(c.avoid_speed, intervote::sim::AvoidSpeed::current);
  EXPECT_EQ(to_json(read_sim_config(json(to_json(c)))), to_json(c));
  EXPECT_EQ(to_json(read_sim_config(json::object())), to_json(SimConfig{}));
}

TEST(sim_config, TheEdgeAndPlacementVariants) {
  using intervote::sim::Cell;
  // Centre: the middle row, 12 cells apart around the centre column (10 of 0..20).
  const SimConfig centre = read_sim_config(json::parse(R"({"placement": "centre"})"));
  EXPECT_EQ(centre.start_cell(), (Cell{4, 10}));
  EXPECT_EQ(centre.target_cell(), (Cell{16, 10}));
  const SimConfig odd = read_sim_config(json::parse(R"({"placement": "centre", "width": 14,
                                                        "height": 6})"));
  EXPECT_EQ(odd.start_cell(), (Cell{0, 2}));
  EXPECT_EQ(odd.target_cell(), (Cell{12, 2}));
  // Random: no fixed cells; the default least distance is written out.
  const SimConfig random = read_sim_config(json::parse(R"({"placement": "random",
                                                           "edge": "wrap"})"));
  EXPECT_EQ(random.edge, intervote::sim::Edge::wrap);
  EXPECT_THROW((void)random.start_cell(), InputError);
  const auto j = to_json(random);
  EXPECT_EQ(j["placement_min_distance"], 12.0);
  EXPECT_FALSE(j.contains("start"));
  EXPECT_FALSE(j.contains("start_heading"));
  EXPECT_EQ(to_json(read_sim_config(json(j))), j);
  EXPECT_EQ(to_json(read_sim_config(json(to_json(centre)))), to_json(centre));
  EXPECT_EQ(to_json(SimConfig{})["edge"], "invisible");
  EXPECT_EQ(to_json(SimConfig{})["placement"], "corners");
}

TEST(sim_config, ErrorsNameTheField) {
  EXPECT_EQ(config_error(R"({"widht": 21})"), "widht");
  EXPECT_EQ(config_error(R"({"widht": 21})", "sim"), "sim.widht");
  EXPECT_EQ(config_error(R"({"width": 0})"), "width");
  EXPECT_EQ(config_error(R"({"width": 2.5})"), "width");
  EXPECT_EQ(config_error(R"({"height": "21"})"), "height");
  EXPECT_EQ(config_error(R"({"obstacle_share": 1})"), "obstacle_share");
  EXPECT_EQ(config_error(R"({"obstacle_share": -0.1})"), "obstacle_share");
  EXPECT_EQ(config_error(R"({"target": {"x": 21, "y": 0}})"), "target.x");
  EXPECT_EQ(config_error(R"({"start": {"x": 0}})"), "start.y");
  EXPECT_EQ(config_error(R"({"start": {"x": 0, "y": 0, "z": 0}})"), "start.z");
  EXPECT_EQ(config_error(R"({"start": {"x": 20, "y": 20}})", "sim"), "sim.target");
  EXPECT_EQ(config_error(R"({"step_limit": -1})"), "step_limit");
  EXPECT_EQ(config_error(R"({"step_limit": 0})"), "step_limit");
  EXPECT_EQ(config_error(R"({"speed_max": 0})"), "speed_max");
  EXPECT_EQ(config_error(R"({"wished_speed": 4})"), "wished_speed");
  EXPECT_EQ(config_error(R"({"start_speed": -1})"), "start_speed");
  EXPECT_EQ(config_error(R"({"start_heading": 360})"), "start_heading");
  EXPECT_EQ(config_error(R"({"perception_radius": -1})"), "perception_radius");
  EXPECT_EQ(config_error(R"({"edge_as_obstacles": true})"), "edge_as_obstacles");
  EXPECT_EQ(config_error(R"({"edge": "torus"})"), "edge");
  EXPECT_EQ(config_error(R"({"edge": true})"), "edge");
  EXPECT_EQ(config_error(R"({"placement": "middle"})"), "placement");
  EXPECT_EQ(config_error(R"({"placement": "centre", "start": {"x": 1, "y": 1}})"), "start");
  EXPECT_EQ(config_error(R"({"placement": "random", "target": {"x": 1, "y": 1}})"), "target");
  EXPECT_EQ(config_error(R"({"placement_min_distance": 5})"), "placement_min_distance");
  EXPECT_EQ(config_error(R"({"placement": "random", "placement_min_distance": -1})"),
            "placement_min_distance");
  // The corners of a 21 × 21 grid are 20√2 = 28.28 apart; across wrapping edges at most 10√2.
  EXPECT_EQ(config_error(R"({"placement": "random", "placement_min_distance": 28.3})"),
            "placement_min_distance");
  EXPECT_EQ(config_error(R"({"placement": "random", "placement_min_distance": 14.2, )"
                         R"("edge": "wrap"})"),
            "placement_min_distance");
  EXPECT_EQ(config_error(R"({"placement": "centre", "width": 12})"), "placement");
  EXPECT_EQ(config_error(R"({"goal_tolerance": 180})"), "goal_tolerance");
  EXPECT_EQ(config_error(R"({"avoid_margin": 90})"), "avoid_margin");
  EXPECT_EQ(config_error(R"({"avoid_speed": "max"})"), "avoid_speed");
  EXPECT_EQ(config_error(R"({"inertia_speed_tolerance": -0.1})"), "inertia_speed_tolerance");
  EXPECT_EQ(config_error(R"([1, 2])", "sim"), "sim");
  EXPECT_EQ(config_error(R"({"width": 1, "height": 1})"), "width");
}

TEST(sim_method, WrittenMethodOverridesItsPreset) {
  const Method m = read_method(json::parse(R"({
    "name": "exact-uniform", "preset": "median-after", "restriction": "exact",
    "select": {"method": "uniform"}, "preference": {"measure": "hausdorff"},
    "vote": {"ties": "min", "tiebreak": "first"}, "split": "whole", "agenda_cap": 50})"));
  EXPECT_EQ(m.name, "exact-uniform");
  EXPECT_EQ(m.restriction, intervote::sim::RestrictionForm::exact);
  EXPECT_EQ(m.options.select.method->name(), "uniform");
  EXPECT_EQ(m.options.preference.measure, intervote::Measure::hausdorff);
  EXPECT_EQ(m.options.vote.rule->name(), "inverse-borda");
  EXPECT_EQ(m.options.vote.rule->parameters(),
            (intervote::Parameters{{"ties", std::string("min")}}));
  EXPECT_EQ(m.options.vote.tiebreak, intervote::TieBreak::first);
  EXPECT_EQ(m.options.split, intervote::SplitPolicy::whole);
  EXPECT_EQ(m.options.agenda_cap, 50u);
  // What the preset gave and was not overridden stays.
  EXPECT_EQ(m.options.alternatives, intervote::AlternativeForm::intervals);
  EXPECT_EQ(m.options.preference.combine, intervote::Combine::sum);

  const Method two = read_method(json::parse(
      R"({"name": "two-bounds-joker", "preset": "product", "avoid": "bounds", "before": "none"})"));
  EXPECT_EQ(two.options.indifference, intervote::Indifference::joker);
  EXPECT_EQ(two.avoid, intervote::sim::AvoidProposals::bounds);
  // A preset's avoid carries over.
  EXPECT_EQ(read_method(json::parse(R"({"name": "x", "preset": "no-indiff-2"})")).avoid,
            intervote::sim::AvoidProposals::bounds);
  // The rules, clone policies and the fallback of the core, by name.
  const Method rules = read_method(json::parse(
      R"({"name": "schulze-best", "preset": "median-after",
          "vote": {"rule": "schulze", "clones": "best"}, "fallback": true})"));
  EXPECT_EQ(rules.options.vote.rule->name(), "schulze");
  EXPECT_EQ(rules.options.vote.clones, intervote::Clones::best);
  EXPECT_TRUE(rules.options.fallback);
  EXPECT_EQ(to_json(read_method(json(to_json(rules)))), to_json(rules));
  // Without a preset: the core's defaults.
  const Method bare = read_method(json::parse(R"({"name": "bare"})"));
  EXPECT_EQ(to_json(bare).at("preference").at("measure"), "hausdorff");
  EXPECT_EQ(bare.restriction, intervote::sim::RestrictionForm::box);
}

// A written method's "baseline": "priority" ranks the simulator's behaviours as the built-in one
// does; another order is a parameter, written back as {"name", "order"}.
TEST(sim_method, BaselinesTakeTheSimulatorsDefaults) {
  const Method p = read_method(json::parse(R"({"name": "p", "baseline": "priority"})"));
  EXPECT_EQ(p.options.baseline->parameters().texts("order"), intervote::sim::priority_order());
  EXPECT_EQ(to_json(p).at("baseline"), "priority");
  const Method q = read_method(
      json::parse(R"({"name": "q", "preset": "priority", "baseline": {"order": ["GoFast"]}})"));
  EXPECT_EQ(q.options.baseline->parameters().texts("order"), std::vector<std::string>{"GoFast"});
  EXPECT_EQ(to_json(q).at("baseline").dump(), R"({"name":"priority","order":["GoFast"]})");
  EXPECT_EQ(to_json(read_method(json(to_json(q)))), to_json(q));
  EXPECT_EQ(to_json(read_method(json::parse(R"({"name": "v", "preset": "priority",
                                                "baseline": ""})")))
                .at("baseline"),
            "");
}

TEST(sim_method, ListsMixNamesAndObjectsAndRoundTrip) {
  const auto ms = read_methods(json::parse(
      R"(["no-indiff-2", {"name": "sharp", "preset": "one-of-result", "select": {"sigma": 0.02}}])"));
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].name, "no-indiff-2");
  EXPECT_EQ(ms[1].options.select.method->name(), "normal-current");
  EXPECT_EQ(ms[1].options.select.method->parameters().number("sigma"), 0.02);
  for (const std::string& name : intervote::sim::builtin_method_names()) {
    const Method m = intervote::sim::method_by_name(name);
    EXPECT_EQ(to_json(read_method(json(to_json(m)))), to_json(m)) << name;
  }
}

TEST(sim_method, ErrorsNameTheKey) {
  EXPECT_EQ(methods_error(R"([{"name": "m", "colour": 1}])"), "methods[0].colour");
  EXPECT_EQ(methods_error(R"([{"preset": "product"}])"), "methods[0].name");
  EXPECT_EQ(methods_error(R"([{"name": ""}])"), "methods[0].name");
  EXPECT_EQ(methods_error(R"([{"name": "m", "preset": "fast"}])"), "methods[0].preset");
  EXPECT_EQ(methods_error(R"(["product", "fast"])"), "methods[1]");
  EXPECT_EQ(methods_error(R"([{"name": "m", "restriction": "ellipse"}])"),
            "methods[0].restriction");
  EXPECT_EQ(methods_error(R"([{"name": "m", "avoid": "two"}])"), "methods[0].avoid");
  EXPECT_EQ(methods_error(R"([{"name": "m", "alternatives": "fuzzy"}])"),
            "methods[0].alternatives");
  EXPECT_EQ(methods_error(R"([{"name": "m", "preference": {"measure": "l2"}}])"),
            "methods[0].preference.measure");
  EXPECT_EQ(methods_error(R"([{"name": "m", "preference": {"weight": 1}}])"),
            "methods[0].preference.weight");
  EXPECT_EQ(methods_error(R"([{"name": "m", "vote": {"rule": "plurality-ish"}}])"),
            "methods[0].vote.rule");
  EXPECT_EQ(methods_error(R"([{"name": "m", "vote": {"seed": 3}}])"), "methods[0].vote.seed");
  EXPECT_EQ(methods_error(R"([{"name": "m", "select": {"sigma": 0}}])"), "methods[0].select.sigma");
  EXPECT_EQ(methods_error(R"([{"name": "m", "select": {"budget": 0}}])"),
            "methods[0].select.budget");
  EXPECT_EQ(methods_error(R"([{"name": "m", "agenda_cap": 0}])"), "methods[0].agenda_cap");
  EXPECT_EQ(methods_error(R"([{"name": "m", "select": {"method": "closest"}}])"),
            "methods[0].select.method");
  // A solver's selector needs a reader that knows it (tests/sim/selectors_test.cpp); a bare
  // reader names the field and the selectors it knows.
  try {
    read_methods(json::parse(R"([{"name": "m", "select": {"method": "consensus"}}])"));
    FAIL() << "a bare reader accepted consensus";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "methods[0].select.method");
    EXPECT_EQ(std::string(e.what()),
              "methods[0].select.method: unknown point selector 'consensus' (median, uniform, "
              "normal-current, closest-current, proposer, chebyshev)");
  }
  // A written method may not take a built-in's name, and names are distinct.
  EXPECT_EQ(methods_error(R"([{"name": "median-after", "preset": "median-before"}])"),
            "methods[0].name");
  EXPECT_EQ(methods_error(R"(["product", "product"])"), "methods[1]");
  EXPECT_EQ(methods_error(R"([{"name": "m"}, {"name": "m"}])"), "methods[1].name");
  EXPECT_EQ(methods_error(R"({"name": "m"})"), "methods");
  EXPECT_EQ(methods_error(R"(["product", {"name": "m"}])"), "");
}

}  // namespace
