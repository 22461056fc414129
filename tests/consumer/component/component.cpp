// One component of an installed intervote used through its own headers, linked with that
// component alone (component/CMakeLists.txt defines INTERVOTE_CONSUMER_<COMPONENT>). The
// solvers decide a scenario that uses their kind of restriction.
#include <cstdio>
#include <filesystem>

#if defined(INTERVOTE_CONSUMER_LINEAR)
#include <intervote/linear/scenario.hpp>
#elif defined(INTERVOTE_CONSUMER_CGAL)
#include <intervote/cgal/polygon_restriction.hpp>
#include <intervote/cgal/scenario.hpp>
// The restriction's header declares the exact types only: CGAL stays out of this unit.
#ifdef CGAL_VERSION_NR
#error "intervote/cgal/polygon_restriction.hpp included CGAL"
#endif
#elif defined(INTERVOTE_CONSUMER_NLOPT)
#include <intervote/nlopt/scenario.hpp>
#elif defined(INTERVOTE_CONSUMER_BUILTINS)
#include <intervote/builtins.hpp>
#elif defined(INTERVOTE_CONSUMER_DRAW)
#include <intervote/draw/decision_svg.hpp>
#elif defined(INTERVOTE_CONSUMER_SIM)
#include <intervote/sim/config.hpp>
#elif defined(INTERVOTE_CONSUMER_EXPERIMENT)
#include <nlohmann/json.hpp>

#include <intervote/experiment/store.hpp>
#endif

#if !defined(INTERVOTE_CONSUMER_SIM) && !defined(INTERVOTE_CONSUMER_EXPERIMENT)
#include <intervote/io/scenario.hpp>
#include <intervote/pipeline/action_selector.hpp>
#endif

namespace {

#if !defined(INTERVOTE_CONSUMER_SIM) && !defined(INTERVOTE_CONSUMER_EXPERIMENT)
// Forbids slow speeds with the component's kind, or a box (builtins): speed 2 is the action.
int decide(intervote::Registry registry, const char* forbid) {
  using namespace intervote;
  const std::string text = std::string(R"({
    "domain": [{"name": "speed", "min": 0, "max": 3},
               {"name": "heading", "min": 0, "max": 360, "circular": true}],
    "behaviors": [{"name": "Go", "propose": {"speed": [0, 2], "heading": [40, 50]},
                   "restrict": [{"forbid": )") +
                           forbid + "}]}], \"vote\": {\"tiebreak\": \"first\"}}";
  const Scenario s = ScenarioReader(std::move(registry)).parse(text);
  const Decision d = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  if (!d.action || (*d.action)[0] < 1.5) {
    std::fprintf(stderr, "unexpected decision\n");
    return 1;
  }
#if defined(INTERVOTE_CONSUMER_DRAW)
  // The decision drawn: its one agenda piece and the winner's outline.
  const std::string svg = draw::decision_svg(s, d);
  if (svg.find("class=\"piece\"") == std::string::npos ||
      svg.find("class=\"winner\"") == std::string::npos) {
    std::fprintf(stderr, "unexpected picture\n");
    return 1;
  }
#endif
  return 0;
}
#endif

}  // namespace

int main() {
  using namespace intervote;
#if defined(INTERVOTE_CONSUMER_BUILTINS)
  return decide(builtin_registry(), R"({"box": {"speed": [0, 1.5]}})");
#elif defined(INTERVOTE_CONSUMER_DRAW)
  return decide(core_registry(), R"({"box": {"speed": [0, 1.5]}})");
#elif defined(INTERVOTE_CONSUMER_SIM)
  const sim::SimConfig config;
  sim::validate(config);
  return sim::action_domain(config).size() == 2 ? 0 : 1;
#elif defined(INTERVOTE_CONSUMER_EXPERIMENT)
  const auto file = std::filesystem::temp_directory_path() / "intervote-consumer.sqlite";
  std::filesystem::remove(file);
  int rc = 0;
  {
    experiment::Store store(file);
    store.open_experiment(nlohmann::json{{"consumer", 1}}, 1);
    rc = store.experiments().size() == 1 ? 0 : 1;
  }
  std::filesystem::remove(file);
  return rc;
#else
  Registry registry;
  register_core(registry);
#if defined(INTERVOTE_CONSUMER_LINEAR)
  linear::register_kinds(registry);
  return decide(std::move(registry), R"({"linear": [{"a": {"speed": 1}, "le": 1.5}]})");
#elif defined(INTERVOTE_CONSUMER_CGAL)
  cgal::register_kinds(registry);
  return decide(std::move(registry), R"({"polygon": {"over": ["speed", "heading"],
                                         "points": [[0, 0], [1.5, 0], [1.5, 90], [0, 90]]}})");
#elif defined(INTERVOTE_CONSUMER_NLOPT)
  nlopt::register_kinds(registry);
  return decide(std::move(registry), R"({"where": "speed < 1.5"})");
#endif
#endif
}
