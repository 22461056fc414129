#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace intervote::experiment {

// Why a step was locked (the agent stayed where it was).
enum class LockCause {
  none,
  no_action,  // the selector found no action
  blocked,    // the action would end on an obstacle or off the grid
};

// "no-action", "blocked", or "" for none: the text of the steps table's lock column.
std::string_view to_string(LockCause cause);
// The inverse of to_string; InputError("lock", ...) for any other text.
LockCause parse_lock_cause(std::string_view text);

// One step of a traced run (the optional steps table).
struct StepRow {
  std::size_t step = 0;
  double x = 0;  // the agent's position after the step
  double y = 0;
  std::optional<double> speed;    // the chosen action; none (NULL) when there is none
  std::optional<double> heading;  // degrees in [0, 360); none (NULL) when there is none
  LockCause lock = LockCause::none;
  double decision_us = 0;      // wall time of the decision, microseconds
  double decision_cpu_us = 0;  // its thread CPU time, microseconds
  std::size_t agenda = 0;      // alternatives voted on

  bool operator==(const StepRow&) const = default;
};

using Trace = std::vector<StepRow>;

}  // namespace intervote::experiment
