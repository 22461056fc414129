#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace intervote::draw {

// One step of a run as the replay page shows it.
struct ReplayFrame {
  std::size_t step = 0;                         // 1, 2, ...
  std::vector<std::array<int, 2>> obstacles;    // obstacle cells (column, row) during the step
  std::vector<std::array<int, 2>> perceived;    // the cells perceived (off the grid, with edges)
  std::array<double, 2> position{};             // the agent after the step (x, y)
  std::string lock = "none";                    // "none", or why it stayed: "no_action", "blocked"
  std::optional<std::array<double, 2>> action;  // (speed, heading) chosen, if any
  std::size_t agenda = 0;                       // agenda size of the decision
  std::string decision_svg;                     // decision_svg() of the step's decision
};

// A traced run of the grid world: the grid, where it started, the target and its steps.
struct ReplayRun {
  std::string title;
  int width = 0, height = 0;        // cells
  std::array<double, 2> start{};    // the agent before the first step
  std::array<int, 2> target{};      // the target cell
  double perception_radius = 0;     // drawn around the agent where it decided
  std::vector<ReplayFrame> frames;  // in step order
};

// One self-contained HTML page (inline SVG and script, nothing fetched) that plays the run: the
// grid with the obstacles of the step, the agent and its trajectory, locked steps marked by
// cause, the target; play/pause and a step slider; beside the grid the step's decision. Opened
// with "#selftest", the page steps through every frame and then sets document.title to
// "selftest ok N" (N frames shown) or "selftest failed: ...".
std::string replay_html(const ReplayRun& run);

}  // namespace intervote::draw
