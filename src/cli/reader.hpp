#pragma once

#include "intervote/io/scenario.hpp"

namespace intervote::cli {

// A scenario reader that knows every restriction kind and point selector this build has: the
// core's, and those of the solver libraries it was built with (polygon, where, ...).
ScenarioReader make_reader();

}  // namespace intervote::cli
