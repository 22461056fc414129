// Decides the paper's kind of situation through the installed package and checks the result:
// built in C++ through the umbrella header and, when the package has intervote::io, read from a
// scenario too (the two must agree).
#include <intervote/intervote.hpp>
#include <intervote/version.hpp>
#ifdef INTERVOTE_CONSUMER_IO
#include <intervote/io/scenario.hpp>
#endif

#include <iostream>

int main() {
  using namespace intervote;
  auto domain = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  Options options;
  options.vote.tiebreak = TieBreak::first;
  ActionSelector selector(domain, options);
  std::vector<Behavior> behaviors{
      {"GoFast", {Alternative::from_bounds(*domain, {{"speed", {1, 3}}})}, {}},
      {"Avoid",
       {Alternative::from_bounds(*domain, {{"speed", {0, 1}}, {"heading", {120, 200}}})},
       {BoxRestriction::from_bounds(domain, {{"heading", {40, 80}}},
                                    BoxRestriction::Mode::forbid)}}};
  const Decision d = selector.decide(behaviors);
  if (d.agenda.size() != 2 || !d.action) {
    std::cerr << "unexpected decision\n";
    return 1;
  }
#ifdef INTERVOTE_CONSUMER_IO
  const Scenario s = ScenarioReader().parse(R"({
    "domain": [{"name": "speed", "min": 0, "max": 3},
               {"name": "heading", "min": 0, "max": 360, "circular": true}],
    "behaviors": [
      {"name": "GoFast", "propose": {"speed": [1, 3]}},
      {"name": "Avoid", "propose": {"speed": [0, 1], "heading": [120, 200]},
       "restrict": [{"forbid": {"box": {"heading": [40, 80]}}}]}],
    "vote": {"tiebreak": "first"}})");
  const Decision read = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  if (read.action != d.action) {
    std::cerr << "the scenario read through intervote::io decides otherwise\n";
    return 1;
  }
#endif
  std::cout << "intervote " << kVersion << ": action speed " << (*d.action)[0] << ", heading "
            << (*d.action)[1] << "\n";
  return 0;
}
