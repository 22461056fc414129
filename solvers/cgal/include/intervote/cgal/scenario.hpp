#pragma once

#include "intervote/io/registry.hpp"

namespace intervote::cgal {

// Registers intervote::cgal's restriction kind "polygon":
//   {"forbid": {"polygon": {"over": ["speed", "heading"],
//                           "points": [[x, y], ...], "holes": [[[x, y], ...], ...]}}}
// x is a value of the first component named in "over", y of the second; "holes" is optional.
// Errors are InputErrors naming the field (".../polygon.points[2]").
void register_kinds(Registry& registry);

}  // namespace intervote::cgal
