#pragma once

#include "intervote/io/scenario.hpp"

namespace intervote::nlopt {

// Registers the restriction kind "where" with a scenario reader:
//   {"keep": {"where": "speed * tan(heading * _pi / 180) < 10"}}
//   {"forbid": {"where": "(x - 3)^2 + (y - 4)^2 < 1"}}
// The spec is a predicate string over the domain's components (see Expression); it becomes a
// PredicateRestriction. A spec that is not a string, a syntax error, an unknown variable or a
// formula that is not a predicate is an InputError naming the field, e.g.
// "behaviors[0].restrict[1].keep.where: unknown variable 'sped' (the components are speed,
// heading)".
void add_nlopt_restrictions(ScenarioReader& reader);

// Registers the point selector "consensus" (ConsensusSelector): {"select": {"method":
// "consensus"}}.
void add_nlopt_selectors(ScenarioReader& reader);

}  // namespace intervote::nlopt
