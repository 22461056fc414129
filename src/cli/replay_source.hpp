#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/sim/config.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/method.hpp"

namespace intervote::cli {

// One step of a run's stored trace (the steps table).
struct StoredStep {
  std::size_t step = 0;
  double x = 0, y = 0;
  std::optional<double> speed, heading;
  std::string lock;  // "" (not locked), "no-action", "blocked"
};

// A traced run as the database holds it, and what re-running its episode needs. This file is
// the one place that knows how a run's episode is keyed and seeded (the runs table's columns,
// read by name, and the experiment's parameters), so a change there is made here alone.
struct StoredRun {
  std::int64_t id = 0;
  std::int64_t experiment = 0;
  std::string method;
  double rate = 0;
  std::size_t run = 0;
  std::uint64_t seed = 0;        // the decisions' (runs.seed)
  std::uint64_t world_seed = 0;  // the world's (runs.world_seed): obstacles, their moves, placement
  nlohmann::json parameters;     // the experiment's canonical parameters
  std::vector<StoredStep> steps;
};

// Run `id` of the database at `db`, with its trace. InputError naming the database or the run
// when the file is no intervote results database, holds no run `id`, or the run has no trace
// (it was not run with --trace).
StoredRun read_stored_run(const std::string& db, std::int64_t id);

// The run's world and method, from its experiment's parameters (InputError naming the field).
struct RunSetup {
  sim::SimConfig config;
  sim::Method method;
};
RunSetup run_setup(const StoredRun& run);

// The run's episode again, before its first step (the agent at its start, the world's
// target set): stepped to the end, it is the stored run.
sim::Episode rerun(const StoredRun& run, const RunSetup& setup);

}  // namespace intervote::cli
