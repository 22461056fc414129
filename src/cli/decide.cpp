#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "help.hpp"
#include "input.hpp"
#include "intervote/builtins.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "repeat.hpp"

namespace intervote::cli {

Command add_decide(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto pretty = std::make_shared<bool>(false);
  auto repeat = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "decide",
      "Run one decision (Algorithm 1) on a scenario and print it as JSON: agenda, ballots, "
      "scores, winner, action, vetoes. See docs/scenario-format.md.");
  sub->add_option("FILE", *file, "scenario JSON file, or - for standard input")->required();
  sub->add_flag("--pretty", *pretty, "indent the JSON output");
  CLI::Option* repeat_opt = sub->add_option(
      "--repeat", *repeat,
      "after the decision, decide the scenario N more times (1 to " + std::to_string(kMaxRepeat) +
          ") reusing its workspace, check each gives the same decision bit for bit, and add "
          "\"timing\": {decisions, cpu_us_mean, cpu_us_min, cpu_us_median}: the thread CPU "
          "time of the decision call alone, in microseconds, over the N repetitions");
  repeat_opt->type_name("N");
  sub->footer(kinds_help(builtin_registry()));
  return {sub, [file, pretty, repeat, repeat_opt] {
            // Checked before the input is read: a bad count should not wait on standard input.
            const std::size_t times = repeat_opt->count() > 0 ? parse_repeat(*repeat) : 0;
            const Scenario s = ScenarioReader(builtin_registry()).parse(read_input(*file));
            const ActionSelector selector(s.domain, s.options);
            // A fresh workspace, as decide without one makes for the call: the same decision,
            // and the repetitions then reuse its grown buffers.
            Workspace workspace;
            const Decision d =
                selector.decide(s.behaviors, s.current, selector.options().vote.seed, workspace);
            nlohmann::ordered_json out = to_json(s, d);
            if (times > 0) out["timing"] = time_decisions(selector, s, d, times, workspace);
            std::cout << out.dump(*pretty ? 2 : -1) << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
