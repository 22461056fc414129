// Decides the paper's kind of situation through the installed package and checks the result.
#include <intervote/pipeline/action_selector.hpp>
#include <intervote/restriction/box_restriction.hpp>
#include <intervote/version.hpp>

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
  std::cout << "intervote " << kVersion << ": action speed " << (*d.action)[0] << ", heading "
            << (*d.action)[1] << "\n";
  return 0;
}
