// The experiment's methods with every point selector, intervote::nlopt's consensus included,
// read through a reader that knows it: benchmarks/configs/selectors.json holds median-after
// fixed but for the selector.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "intervote/error.hpp"
#include "intervote/nlopt/scenario.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/method.hpp"

namespace {

using intervote::InputError;
using intervote::ScenarioReader;
using intervote::sim::Method;
using intervote::sim::method_by_name;
using intervote::sim::read_method;
using intervote::sim::read_methods;
using nlohmann::json;

ScenarioReader nlopt_reader() {
  intervote::Registry registry = intervote::core_registry();
  intervote::nlopt::register_kinds(registry);
  return ScenarioReader(std::move(registry));
}

json selectors_config() {
  std::ifstream in(INTERVOTE_SELECTORS_CONFIG);
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}

// A method's record without its name and its point selector.
json without_selector(const Method& m) {
  json j = json::parse(to_json(m).dump());
  j.erase("name");
  j["select"].erase("method");
  return j;
}

TEST(sim_selectors, TheConfigVariesOnlyTheSelectorOfMedianAfter) {
  const json cfg = selectors_config();
  const std::vector<Method> methods = read_methods(cfg.at("methods"), "methods", nlopt_reader());
  ASSERT_EQ(methods.size(), 7u);
  std::set<std::string> selectors;
  const json base = without_selector(method_by_name("median-after"));
  for (const Method& m : methods) {
    SCOPED_TRACE(m.name);
    selectors.insert(std::string(m.options.select.method->name()));
    EXPECT_EQ(without_selector(m), base);
    // The record reads back to the same method, through the same reader.
    EXPECT_EQ(to_json(read_method(json::parse(to_json(m).dump()), "m", nlopt_reader())),
              to_json(m));
  }
  EXPECT_EQ(selectors,
            (std::set<std::string>{"median", "uniform", "normal-current", "closest-current",
                                   "proposer", "consensus", "chebyshev"}));
  EXPECT_EQ(cfg.at("rates"), json::parse("[5, 10, 15, 20, 25]"));  // the paper's
}

TEST(sim_selectors, ConsensusDecidesEveryStepOfAnEpisode) {
  const Method m = read_method(
      json::parse(R"({"name": "c", "preset": "median-after", "select": {"method": "consensus"}})"),
      "method", nlopt_reader());
  ASSERT_NE(m.options.select.method, nullptr);
  EXPECT_EQ(m.options.select.method->name(), "consensus");
  const intervote::sim::SimConfig c;
  std::size_t moves = 0;
  const intervote::sim::StepObserver count = [&](const intervote::sim::StepRecord& r) {
    moves += r.lock == intervote::sim::Lock::none;
  };
  const auto a = intervote::sim::run_episode(c, m, 15, 0, {7, 7}, &count);
  const auto b = intervote::sim::run_episode(c, m, 15, 0, {7, 7});
  EXPECT_GT(moves, 0u);
  EXPECT_EQ(a.locked_no_action, 0u);  // the box restrictions always leave a region
  // Deterministic, the new metrics included.
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.locked_blocked, b.locked_blocked);
  EXPECT_EQ(a.smoothness, b.smoothness);
  EXPECT_EQ(a.clearance_min, b.clearance_min);
}

TEST(sim_selectors, AnUnknownSelectorNamesTheFieldAndTheKnownOnes) {
  try {
    read_methods(json::parse(R"([{"name": "c", "preset": "median-after",
                                  "select": {"method": "closest"}}])"),
                 "methods", nlopt_reader());
    FAIL() << "an unknown selector was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "methods[0].select.method");
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown point selector 'closest'"), std::string::npos) << what;
    EXPECT_NE(what.find("chebyshev, consensus)"), std::string::npos) << what;
  }
}

}  // namespace
