#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "help.hpp"
#include "input.hpp"
#include "intervote/builtins.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace intervote::cli {

Command add_decide(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto pretty = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "decide",
      "Run one decision (Algorithm 1) on a scenario and print it as JSON: agenda, ballots, "
      "scores, winner, action, vetoes. See docs/scenario-format.md.");
  sub->add_option("FILE", *file, "scenario JSON file, or - for standard input")->required();
  sub->add_flag("--pretty", *pretty, "indent the JSON output");
  sub->footer(kinds_help(builtin_registry()));
  return {sub, [file, pretty] {
            const Scenario s = ScenarioReader(builtin_registry()).parse(read_input(*file));
            const ActionSelector selector(s.domain, s.options);
            const Decision d = selector.decide(s.behaviors, s.current);
            std::cout << to_json(s, d).dump(*pretty ? 2 : -1) << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
