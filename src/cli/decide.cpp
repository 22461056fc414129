#include "decide.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "help.hpp"
#include "input.hpp"
#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "repeat.hpp"

namespace intervote::cli {

nlohmann::ordered_json decide_scenario(const Scenario& s, Workspace& workspace,
                                       std::size_t repeat) {
  const ActionSelector selector(s.domain, s.options);
  const Decision d =
      selector.decide(s.behaviors, s.current, selector.options().vote.seed, workspace);
  nlohmann::ordered_json out = to_json(s, d);
  if (repeat > 0) out["timing"] = time_decisions(selector, s, d, repeat, workspace);
  return out;
}

namespace {

int decide_stream(const std::string& file, const ScenarioReader& reader) {
  if (file == "-") return decide_lines(std::cin, std::cout, reader, "<stdin>");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open file");
  return decide_lines(in, std::cout, reader, file);
}

}  // namespace

Command add_decide(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto pretty = std::make_shared<bool>(false);
  auto jsonl = std::make_shared<bool>(false);
  auto repeat = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "decide",
      "Run one decision (Algorithm 1) on a scenario and print it as JSON: agenda, ballots, "
      "scores, winner, action, vetoes (--jsonl: one a line). See docs/scenario-format.md; the "
      "format's JSON Schema is docs/scenario.schema.json.");
  sub->add_option("FILE", *file, "scenario JSON file, or - for standard input")->required();
  CLI::Option* pretty_opt = sub->add_flag("--pretty", *pretty, "indent the JSON output");
  CLI::Option* repeat_opt = sub->add_option(
      "--repeat", *repeat,
      "after the decision, decide the scenario N more times (1 to " + std::to_string(kMaxRepeat) +
          ") reusing its workspace, check each gives the same decision bit for bit, and add "
          "\"timing\": {decisions, cpu_us_mean, cpu_us_min, cpu_us_median}: the thread CPU "
          "time of the decision call alone, in microseconds, over the N repetitions");
  repeat_opt->type_name("N");
  sub->add_flag("--jsonl", *jsonl,
                "JSON Lines: one scenario per line of FILE (or - for standard input), one line "
                "out per scenario, in order: its decision, or {\"error\": {\"line\", \"status\", "
                "\"field\", \"message\"}} for a line that fails, and the stream goes on; blank "
                "lines are skipped. Exit status 0 when every line gave a decision, else 2 "
                "(invalid input), 3 (a limit was hit on some line) or 1 (an internal error on "
                "some line), the gravest")
      ->excludes(pretty_opt)
      ->excludes(repeat_opt);
  sub->footer(kinds_help(builtin_registry()));
  return {sub, [file, pretty, jsonl, repeat, repeat_opt] {
            // Checked before the input is read: a bad count should not wait on standard input.
            const std::size_t times = repeat_opt->count() > 0 ? parse_repeat(*repeat) : 0;
            const ScenarioReader reader(builtin_registry());
            if (*jsonl) return decide_stream(*file, reader);
            const Scenario s = reader.parse(read_input(*file));
            // A fresh workspace, as decide without one makes for the call: the same decision,
            // and the repetitions then reuse its grown buffers.
            Workspace workspace;
            std::cout << decide_scenario(s, workspace, times).dump(*pretty ? 2 : -1) << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
