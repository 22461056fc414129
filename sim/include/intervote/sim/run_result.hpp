#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace intervote::sim {

// One run of the experiment: an agent crossing the grid under one method at one change rate.
// Everything but the decision times is a function of (configuration, method, rate, seeds).
struct RunResult {
  std::string method;
  double rate = 0;                   // percent of the obstacles that move each step
  std::size_t run = 0;               // index of the run within (method, rate)
  std::uint64_t seed = 0;            // the decisions': from (experiment seed, method, rate, run)
  std::uint64_t world_seed = 0;      // the world's: from (experiment seed, rate, run) alone
  bool success = false;              // reached the target within the step limit
  std::size_t steps = 0;             // steps taken (to the target, or the step limit)
  std::size_t locked_no_action = 0;  // the selector found no action
  std::size_t locked_blocked = 0;    // the action would end on an obstacle or off the grid
  double decision_us_mean = 0;       // wall time of ActionSelector::decide, microseconds
  double decision_us_median = 0;
  double decision_us_max = 0;
  double decision_cpu_us_mean = 0;  // thread CPU time of ActionSelector::decide, microseconds
  double decision_cpu_us_median = 0;
  double decision_cpu_us_max = 0;
  double agenda_mean = 0;  // agenda size (pieces voted on) per decision
  std::size_t agenda_max = 0;
  // Mean absolute heading change between consecutive moves, degrees on the circle (a move: a
  // step that was not locked, at a speed above 0); none with fewer than two moves.
  std::optional<double> smoothness;
  // Least distance over the run from the agent's position after a step to the nearest obstacle
  // cell (a closed unit square) of that step's world; none when no step saw an obstacle.
  std::optional<double> clearance_min;

  std::size_t locked() const { return locked_no_action + locked_blocked; }
};

}  // namespace intervote::sim
