#pragma once

#include <cstddef>
#include <functional>
#include <istream>
#include <ostream>

#include <nlohmann/json.hpp>

#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/workspace.hpp"

namespace intervote::cli {

// What `decide` adds to a decision: each agenda entry's region (--regions); `seen`, when set,
// is handed the decision itself (--svg draws it).
struct DecideExtras {
  bool regions = false;
  std::function<void(const Decision&)> seen;
};

// The decision on `s` as `decide` prints it (to_json), made on `workspace`; with repeat > 0,
// decided that many more times and timed (`decide --repeat`, repeat.hpp).
nlohmann::ordered_json decide_scenario(const Scenario& s, Workspace& workspace,
                                       std::size_t repeat = 0, const DecideExtras& extras = {});

// `decide --jsonl`: one scenario per line of `in`, one line on `out` per scenario, in order:
// the decision, or {"error": {"line", "status", "field", "message"}} for a line that fails (the
// stream goes on). Blank lines are skipped. Returns the exit status: 0 when every line gave a
// decision, else the gravest of the lines' failures: 1 (internal) over 3 (a limit) over 2
// (invalid input). A line longer than the input limit (kMaxInputMiB) is a limit on that line.
// Throws InputError on `name` (the input's name) only when `in` itself cannot be read.
int decide_lines(std::istream& in, std::ostream& out, const ScenarioReader& reader,
                 const std::string& name, const DecideExtras& extras = {});

}  // namespace intervote::cli
