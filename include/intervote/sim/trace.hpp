#pragma once

#include "intervote/experiment/step_row.hpp"
#include "intervote/sim/episode.hpp"

namespace intervote::sim {

// The steps table's row of one simulator step (intervote::experiment knows no simulator).
inline experiment::StepRow step_row(const StepRecord& s) {
  experiment::StepRow row;
  row.step = s.step;
  row.x = s.position.x;
  row.y = s.position.y;
  if (s.action) {
    row.speed = (*s.action)[0];
    row.heading = (*s.action)[1];
  }
  row.lock = s.lock == Lock::no_action ? experiment::LockCause::no_action
             : s.lock == Lock::blocked ? experiment::LockCause::blocked
                                       : experiment::LockCause::none;
  row.decision_us = s.decision_us;
  row.agenda = s.agenda;
  return row;
}

// An observer that appends every step of an episode to `trace`.
inline StepObserver trace_into(experiment::Trace& trace) {
  return [&trace](const StepRecord& s) { trace.push_back(step_row(s)); };
}

}  // namespace intervote::sim
