#pragma once

// Shared by the experiment tests: unique temporary files and a fake episode whose result is a
// pure function of the task's seed (its decision times excepted, as with the real simulator).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "intervote/experiment/plan.hpp"
#include "intervote/experiment/seed.hpp"
#include "intervote/experiment/step_row.hpp"
#include "intervote/sim/run_result.hpp"

namespace intervote::experiment::test {

// A fresh directory under the system's temp dir, removed with everything in it at the end.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    std::random_device device;
    path_ = std::filesystem::temp_directory_path() /
            ("intervote-experiment-" + std::to_string(getpid()) + "-" + std::to_string(counter++) +
             "-" + std::to_string(device()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The numbers a run's seed decides, drawn by splitmix64 steps.
inline std::uint64_t draw(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  return fmix(state);
}

inline sim::RunResult fake_result(const Task& task, Trace* trace) {
  std::uint64_t state = task.seed;
  sim::RunResult r;
  r.method = task.method;
  r.rate = task.rate;
  r.run = task.run;
  r.seed = task.seed;
  r.world_seed = task.world_seed;
  r.steps = 10 + draw(state) % 50;
  r.success = r.steps < 50;
  r.locked_no_action = draw(state) % (r.steps / 4 + 1);
  r.locked_blocked = draw(state) % (r.steps / 4 + 1);
  r.agenda_max = 1 + draw(state) % 20;
  r.agenda_mean = static_cast<double>(r.agenda_max) / 2.0 + 0.25;
  // Wall-clock-like: differs from one computation to the next.
  static std::atomic<int> calls{0};
  r.decision_us_mean = 10.0 + calls++ % 7;
  r.decision_us_median = r.decision_us_mean - 1;
  r.decision_us_max = r.decision_us_mean * 3;
  r.decision_cpu_us_mean = r.decision_us_mean / 2;
  r.decision_cpu_us_median = r.decision_us_median / 2;
  r.decision_cpu_us_max = r.decision_us_max / 2;
  if (trace) {
    for (std::size_t s = 0; s < r.steps; ++s) {
      StepRow row;
      row.step = s;
      row.x = static_cast<double>(draw(state) % 2100) / 100.0;
      row.y = static_cast<double>(draw(state) % 2100) / 100.0;
      const bool locked = s < r.locked_no_action;
      if (!locked) {
        row.speed = static_cast<double>(draw(state) % 300) / 100.0;
        if (s % 3 != 0) row.heading = static_cast<double>(draw(state) % 3600) / 10.0;
      }
      row.lock = locked ? LockCause::no_action
                        : (s < r.locked_no_action + r.locked_blocked ? LockCause::blocked
                                                                     : LockCause::none);
      row.decision_us = 5.0;
      row.decision_cpu_us = 4.5;
      row.agenda = s % 5;
      trace->push_back(row);
    }
  }
  // From a stream of their own, so the draws above stay as they were, trace or not; some NULL,
  // as in real runs.
  std::uint64_t other = fmix(task.seed ^ 0x5eed);
  if (r.steps % 3 != 0) r.smoothness = static_cast<double>(draw(other) % 1800) / 10.0;
  if (r.steps % 4 != 0) r.clearance_min = static_cast<double>(draw(other) % 200) / 64.0;
  return r;
}

// The same, taking `delay` of wall time.
inline auto slow_episode(std::chrono::milliseconds delay) {
  return [delay](const Task& task, Trace* trace) {
    std::this_thread::sleep_for(delay);
    return fake_result(task, trace);
  };
}

}  // namespace intervote::experiment::test
