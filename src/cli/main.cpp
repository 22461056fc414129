// intervote: behaviour-based action selection by voting over continuous alternatives.
// Exit status: 0 success (a locked decision included), 2 invalid input or usage,
// 3 a documented limit reached (e.g. the agenda cap), 1 an internal error.
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "exit_status.hpp"
#include "intervote/version.hpp"

int main(int argc, char** argv) {
  using namespace intervote;
  // One try around everything: building the command line can throw too (out of memory).
  try {
    CLI::App app{"intervote: action selection by voting over continuous alternatives"};
    app.set_version_flag("--version", std::string("intervote ") + kVersion);
    app.require_subcommand(1);
    std::vector<cli::Command> commands{
        cli::add_decide(app), cli::add_vote(app),   cli::add_experiment(app), cli::add_merge(app),
        cli::add_export(app), cli::add_growth(app), cli::add_replay(app)};
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      std::cerr << "intervote: " << e.what() << " (see --help)\n";
      return 2;
    }
    for (const cli::Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (...) {
    return cli::report_error(std::current_exception(), std::cerr);
  }
  return 2;
}
