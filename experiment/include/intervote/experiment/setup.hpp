#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/experiment/plan.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/method.hpp"

namespace intervote::experiment {

// Most runs per method and rate, on the command line as in the configuration.
inline constexpr std::uint64_t kMaxRuns = 1'000'000'000;

// `intervote experiment`'s command line.
struct ExperimentArgs {
  std::string config;
  std::string db;
  std::size_t runs = 200;
  std::string methods;
  std::string rates;
  std::uint64_t seed = 1;
  std::size_t jobs = 1;
  std::string shard;
  bool trace = false;
  bool mpi = false;
  bool runs_given = false, seed_given = false;  // on the command line (it wins over the config)
};

// One world configuration of a sweep: one experiment in the database.
struct World {
  std::string name;  // empty for the single world of a configuration without "worlds"
  sim::SimConfig config;
  // The experiment's record (Store::open_experiment): what determines its runs' results, and
  // the world's name in a sweep.
  nlohmann::json parameters;
};

// What one invocation runs: every world x methods x rates x runs, from the configuration file
// and the command line (the command line wins).
struct ExperimentSetup {
  std::vector<World> worlds;
  std::vector<sim::Method> known;   // the built-in methods, then the configuration's own
  std::vector<std::string> chosen;  // the methods to run
  std::vector<double> rates;
  std::size_t runs = 0;
  std::uint64_t seed = 0;

  // The method of that name; InputError("methods", ...) listing the known ones otherwise.
  const sim::Method& method(const std::string& name) const;
};

// Reads and checks the configuration, the text of args.config (none: the defaults), with the
// command line (docs/sweeps.md); InputError naming the field.
ExperimentSetup read_setup(const ExperimentArgs& args, const std::optional<std::string>& config);

// Each world's plan (experiment::make_plan), restricted to the shard, in the worlds' order.
std::vector<std::vector<experiment::Task>> make_plans(const ExperimentSetup& setup,
                                                      experiment::Shard shard);

}  // namespace intervote::experiment
