#pragma once

#include "intervote/io/registry.hpp"

namespace intervote::linear {

// Registers intervote::linear's restriction kind "linear", a conjunction of half-spaces:
//   {"forbid": {"linear": [{"a": {"speed": 1, "turn": 0.5}, "le": 2}, {"a": ..., "ge": 0}]}}
// Each half-space names its non-zero coefficients ("a") and one bound, "le" (a x <= le) or
// "ge" (a x >= ge). Errors are InputErrors naming the field (".../linear[1].a.turn").
void register_kinds(Registry& registry);

}  // namespace intervote::linear
