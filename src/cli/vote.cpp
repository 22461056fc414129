#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "help.hpp"
#include "input.hpp"
#include "intervote/builtins.hpp"
#include "intervote/io/ballot_file.hpp"
#include "intervote/io/json_input.hpp"

namespace intervote::cli {

Command add_vote(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "vote",
      "Score explicit ballots over named alternatives (no geometry) and print "
      "{\"scores\": {...}, \"winner\": ...}. A nested list in a ballot is a group of ties.");
  sub->add_option("FILE", *file, "ballot JSON file, or - for standard input")->required();
  sub->footer(
      section("Voting rules (vote.rule) [parameters = default]", builtin_registry().rules.help()));
  return {sub, [file] {
            const BallotFile f = read_ballot_file(json_in::parse(read_input(*file), "ballots file"),
                                                  builtin_registry());
            std::cout << count_ballot_file(f).dump() << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
