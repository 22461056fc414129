#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "intervote/experiment/plan.hpp"
#include "intervote/experiment/runner.hpp"
#include "intervote/experiment/setup.hpp"
#include "intervote/experiment/store.hpp"

namespace intervote::experiment {

struct SweepReport {
  std::size_t computed = 0;
  std::size_t already_stored = 0;
};

// Runs plans[w] for setup.worlds[w], each world its own experiment in the store, one world
// after the other (experiment::run_experiment). An EpisodeError of a sweep names the world.
SweepReport run_sweep(experiment::Store& store, const ExperimentSetup& setup,
                      const std::vector<std::vector<experiment::Task>>& plans,
                      const experiment::RunnerOptions& options);

// The summary table of each world's runs stored so far; in a sweep each under a line
// "world NAME", the tables separated by an empty line.
std::string sweep_summary(const experiment::Store& store, const ExperimentSetup& setup);

}  // namespace intervote::experiment
