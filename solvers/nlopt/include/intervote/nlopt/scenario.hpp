#pragma once

#include "intervote/io/registry.hpp"

namespace intervote::nlopt {

// Registers intervote::nlopt's restriction kind "where":
//   {"keep": {"where": "speed * tan(heading * _pi / 180) < 10"}}
//   {"forbid": {"where": "(x - 3)^2 + (y - 4)^2 < 1"}}
// The spec is a predicate string over the domain's components (see Expression); it becomes a
// PredicateRestriction. A spec that is not a string, a syntax error, an unknown variable or a
// formula that is not a predicate is an InputError naming the field, e.g.
// "behaviors[0].restrict[1].keep.where: unknown variable 'sped' (the components are speed,
// heading)". Registers its point selector "consensus" (ConsensusSelector) too:
//   {"select": {"method": "consensus"}}.
void register_kinds(Registry& registry);

}  // namespace intervote::nlopt
