#pragma once

#include "intervote/io/scenario.hpp"

namespace intervote::cgal {

// Registers the "polygon" restriction kind with a scenario reader:
//   {"forbid": {"polygon": {"over": ["speed", "heading"],
//                           "points": [[x, y], ...], "holes": [[[x, y], ...], ...]}}}
// x is a value of the first component named in "over", y of the second; "holes" is optional.
// Errors are InputErrors naming the field (".../polygon.points[2]").
void add_cgal_restrictions(ScenarioReader& reader);

}  // namespace intervote::cgal

namespace intervote {
using cgal::add_cgal_restrictions;
}  // namespace intervote
