#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <iosfwd>
#include <vector>

#include "intervote/error.hpp"
#include "intervote/experiment/plan.hpp"
#include "intervote/experiment/progress.hpp"
#include "intervote/experiment/step_row.hpp"
#include "intervote/experiment/store.hpp"
#include "intervote/sim/run_result.hpp"

namespace intervote::experiment {

// Computes one run. Called from several threads at once, so it must be safe to call concurrently,
// and its result (decision times aside) must be a function of the task alone — its seeds above all
// — for results to be the same for any job count and shard. It fills `trace` when given one
// (RunnerOptions::trace). Its result's method, rate, run, seed and world seed must be the task's.
using Episode = std::function<sim::RunResult(const Task& task, Trace* trace)>;

struct RunnerOptions {
  std::size_t jobs = 1;              // worker threads calling the episode (>= 1)
  bool trace = false;                // record each run's steps in the steps table
  std::ostream* progress = nullptr;  // nullptr: &std::cerr
  ProgressStyle progress_style = ProgressStyle::automatic;
};

struct RunReport {
  std::size_t planned = 0;         // tasks in the plan (the shard)
  std::size_t already_stored = 0;  // skipped: stored by an earlier or a concurrent process
  std::size_t computed = 0;        // computed and written now
  double seconds = 0;              // wall time
};

// The episode threw: the runner stopped after writing every run that had finished.
class EpisodeError : public Error {
 public:
  EpisodeError(const Task& task, std::exception_ptr cause, const std::string& what);
  const Task& task() const noexcept { return task_; }
  std::exception_ptr cause() const noexcept { return cause_; }

 private:
  Task task_;
  std::exception_ptr cause_;
};

// Runs the plan's tasks not yet stored for the experiment: `jobs` threads call the episode, this
// thread writes each result in its own transaction as soon as it arrives (the store's connection
// never leaves this thread). Killed at any point, it has lost at most the runs in flight; run again
// it does only what is missing. Throws EpisodeError when the episode throws (after writing the
// runs already finished, and waiting for the ones in flight), the store's Error when a write
// fails, InputError for jobs == 0.
RunReport run_experiment(Store& store, std::int64_t experiment, const std::vector<Task>& plan,
                         const Episode& episode, const RunnerOptions& options = {});

}  // namespace intervote::experiment
