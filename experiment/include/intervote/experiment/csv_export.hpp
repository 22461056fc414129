#pragma once

#include <filesystem>
#include <iosfwd>
#include <vector>

#include "intervote/experiment/store.hpp"

namespace intervote::experiment {

// Tidy CSV (RFC 4180, a header line, numbers in shortest round-trip form, '.' decimal point in any
// locale), ordered by experiment, method, rate and run whatever the order the runs were computed
// in.

// One row per run: experiment, experiment_seed, world (world_name: empty outside a sweep), method,
// rate, run, seed, world_seed, success (0/1), steps, locked_no_action, locked_blocked,
// decision_us_mean, decision_us_median, decision_us_max, decision_cpu_us_mean,
// decision_cpu_us_median, decision_cpu_us_max, agenda_mean, agenda_max, smoothness,
// clearance_min (these two empty when NULL).
void write_runs_csv(const Store& store, std::ostream& out);
// One row per experiment: experiment, seed, world, version, host, date, parameters (JSON).
void write_experiments_csv(const Store& store, std::ostream& out);
// One row per traced step: experiment, method, rate, run, step, x, y, speed, heading, lock,
// decision_us, decision_cpu_us, agenda (speed, heading and lock empty when NULL).
void write_steps_csv(const Store& store, std::ostream& out);

// Writes runs.csv and experiments.csv, and steps.csv when a trace is stored, into directory
// (created if missing; each file replaced whole, never left half-written). Returns the files.
std::vector<std::filesystem::path> export_csv(const std::filesystem::path& database,
                                              const std::filesystem::path& directory);

}  // namespace intervote::experiment
