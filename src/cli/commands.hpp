#pragma once

#include <CLI/CLI.hpp>

namespace intervote::cli {

// Each command registers its subcommand and sets `run` to what it does when chosen; the
// function returns the process exit status.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_decide(CLI::App& app);
Command add_vote(CLI::App& app);
Command add_experiment(CLI::App& app);
Command add_merge(CLI::App& app);
Command add_export(CLI::App& app);
Command add_growth(CLI::App& app);
Command add_replay(CLI::App& app);

}  // namespace intervote::cli
