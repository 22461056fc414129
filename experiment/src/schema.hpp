#pragma once

// The results schema, version kSchemaVersion (store.hpp). A change to it is a new version.
namespace intervote::experiment {

// Seeds are stored as decimal text: SQLite integers are signed 64-bit, seeds are unsigned.
inline constexpr const char* kSchema = R"sql(
CREATE TABLE experiments (
  id INTEGER PRIMARY KEY,
  parameters TEXT NOT NULL,  -- canonical JSON
  seed TEXT NOT NULL,        -- unsigned 64-bit, decimal
  version TEXT NOT NULL,
  host TEXT NOT NULL,
  date TEXT NOT NULL,        -- ISO 8601 UTC
  UNIQUE (parameters, seed)
);
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  experiment INTEGER NOT NULL REFERENCES experiments (id),
  method TEXT NOT NULL,
  rate REAL NOT NULL,        -- percent of the obstacles that move each step
  run INTEGER NOT NULL,
  seed TEXT NOT NULL,        -- the decisions': unsigned 64-bit, decimal
  world_seed TEXT NOT NULL,  -- the world's, the same for every method at (rate, run)
  success INTEGER NOT NULL CHECK (success IN (0, 1)),
  steps INTEGER NOT NULL,
  locked_no_action INTEGER NOT NULL,
  locked_blocked INTEGER NOT NULL,
  decision_us_mean REAL NOT NULL,
  decision_us_median REAL NOT NULL,
  decision_us_max REAL NOT NULL,
  decision_cpu_us_mean REAL NOT NULL,    -- thread CPU time of the decisions, microseconds
  decision_cpu_us_median REAL NOT NULL,
  decision_cpu_us_max REAL NOT NULL,
  agenda_mean REAL NOT NULL,
  agenda_max INTEGER NOT NULL,
  smoothness REAL,           -- mean |heading change| between moves, degrees; NULL: < 2 moves
  clearance_min REAL,        -- least distance to an obstacle cell; NULL: no obstacle seen
  UNIQUE (experiment, method, rate, run)
);
CREATE TABLE steps (
  run INTEGER NOT NULL REFERENCES runs (id),
  step INTEGER NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  speed REAL,                -- NULL: no action
  heading REAL,              -- NULL: no action or no heading
  lock TEXT CHECK (lock IN ('no-action', 'blocked')),  -- NULL: not locked
  decision_us REAL NOT NULL,
  decision_cpu_us REAL NOT NULL,
  agenda INTEGER NOT NULL,
  PRIMARY KEY (run, step)
) WITHOUT ROWID;
)sql";

inline constexpr const char* kRunColumns =
    "method, rate, run, seed, world_seed, success, steps, locked_no_action, locked_blocked, "
    "decision_us_mean, decision_us_median, decision_us_max, decision_cpu_us_mean, "
    "decision_cpu_us_median, decision_cpu_us_max, agenda_mean, agenda_max, smoothness, "
    "clearance_min";

}  // namespace intervote::experiment
