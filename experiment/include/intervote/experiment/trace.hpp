#pragma once

#include "intervote/experiment/step_row.hpp"
#include "intervote/sim/episode.hpp"

namespace intervote::experiment {

// The steps table's row of one simulator step.
inline StepRow step_row(const sim::StepRecord& s) {
  StepRow row;
  row.step = s.step;
  row.x = s.position.x;
  row.y = s.position.y;
  if (s.action) {
    row.speed = (*s.action)[0];
    row.heading = (*s.action)[1];
  }
  row.lock = s.lock == sim::Lock::no_action ? LockCause::no_action
             : s.lock == sim::Lock::blocked ? LockCause::blocked
                                            : LockCause::none;
  row.decision_us = s.decision_us;
  row.decision_cpu_us = s.decision_cpu_us;
  row.agenda = s.agenda;
  return row;
}

// An observer that appends every step of an episode to `trace`.
inline sim::StepObserver trace_into(Trace& trace) {
  return [&trace](const sim::StepRecord& s) { trace.push_back(step_row(s)); };
}

}  // namespace intervote::experiment
