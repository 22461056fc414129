#pragma once

#include "intervote/sim/config.hpp"
#include "intervote/sim/grid.hpp"

namespace intervote {
class Rng;
}

namespace intervote::sim {

// Where a run's agent starts and where its target lies.
struct Endpoints {
  Cell start;
  Cell target;
  friend bool operator==(const Endpoints&, const Endpoints&) = default;
};

// The config's fixed cells (corners, centre), or with Placement::random a start uniform over
// the cells that have a cell at least placement_min_distance away, then a target uniform over
// those cells (distances between centres, across the edges when they wrap). Draws from rng only
// for Placement::random; requires a validated config.
Endpoints place(const SimConfig& config, Rng& rng);

}  // namespace intervote::sim
