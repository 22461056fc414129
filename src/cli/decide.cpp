#include "decide.hpp"

#include <array>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "help.hpp"
#include "input.hpp"
#include "intervote/builtins.hpp"
#include "intervote/draw/decision_svg.hpp"
#include "intervote/error.hpp"
#include "intervote/io/region_json.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "repeat.hpp"

namespace intervote::cli {

nlohmann::ordered_json decide_scenario(const Scenario& s, Workspace& workspace, std::size_t repeat,
                                       const DecideExtras& extras) {
  const ActionSelector selector(s.domain, s.options);
  const Decision d =
      selector.decide(s.behaviors, s.current, selector.options().vote.seed, workspace);
  nlohmann::ordered_json out = to_json(s, d);
  if (extras.regions) add_regions(s, d, out);
  if (repeat > 0) out["timing"] = time_decisions(selector, s, d, repeat, workspace);
  if (extras.seen) extras.seen(d);
  return out;
}

namespace {

int decide_stream(const std::string& file, const ScenarioReader& reader,
                  const DecideExtras& extras) {
  if (file == "-") return decide_lines(std::cin, std::cout, reader, "<stdin>", extras);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open file");
  return decide_lines(in, std::cout, reader, file, extras);
}

// "A,B" as two component names (checked against the domain by decision_svg).
std::array<std::string, 2> parse_plane(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos || comma == 0 ||
      comma + 1 == text.size())
    throw InputError("--plane", "expected two component names A,B, got '" + text + "'");
  return {text.substr(0, comma), text.substr(comma + 1)};
}

}  // namespace

Command add_decide(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto pretty = std::make_shared<bool>(false);
  auto jsonl = std::make_shared<bool>(false);
  auto repeat = std::make_shared<std::string>();
  auto regions = std::make_shared<bool>(false);
  auto svg = std::make_shared<std::string>();
  auto plane = std::make_shared<std::string>();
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
  sub->add_flag("--regions", *regions,
                "add each agenda entry's exact region as \"region\": boxes, polygons with holes, "
                "polytopes' half-spaces, or a paving's cells marked inside or boundary (see "
                "docs/scenario-format.md)");
  CLI::Option* svg_opt = sub->add_option(
      "--svg", *svg,
      "also draw the decision into OUT.svg: the action space in the plane of two components "
      "(polar for a circular heading and a linear speed), proposals, restrictions, the agenda's "
      "pieces coloured by score, the winner, the action and the current action (see "
      "docs/visualisation.md)");
  svg_opt->type_name("OUT.svg");
  sub->add_option("--plane", *plane,
                  "the two components --svg draws (required over more than two components)")
      ->type_name("A,B")
      ->needs(svg_opt);
  CLI::Option* jsonl_opt = sub->get_option("--jsonl");
  svg_opt->excludes(jsonl_opt);
  sub->footer(kinds_help(builtin_registry()));
  return {sub, [file, pretty, jsonl, repeat, repeat_opt, regions, svg, svg_opt, plane] {
            // Checked before the input is read: a bad count should not wait on standard input.
            const std::size_t times = repeat_opt->count() > 0 ? parse_repeat(*repeat) : 0;
            DecideExtras extras{*regions, {}};
            draw::SvgOptions svg_options;
            if (!plane->empty()) svg_options.plane = parse_plane(*plane);
            const ScenarioReader reader(builtin_registry());
            if (*jsonl) return decide_stream(*file, reader, extras);
            const Scenario s = reader.parse(read_input(*file));
            std::string picture;
            if (svg_opt->count() > 0)
              extras.seen = [&](const Decision& d) {
                try {
                  picture = draw::decision_svg(s, d, svg_options);
                } catch (const InputError& e) {  // the library's "plane" is the option here
                  if (e.field() != "plane") throw;
                  throw InputError("--plane", std::string(e.what()).substr(e.field().size() + 2));
                }
              };
            // A fresh workspace, as decide without one makes for the call: the same decision,
            // and the repetitions then reuse its grown buffers.
            Workspace workspace;
            const std::string out =
                decide_scenario(s, workspace, times, extras).dump(*pretty ? 2 : -1);
            if (svg_opt->count() > 0) write_file(*svg, picture);
            std::cout << out << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
