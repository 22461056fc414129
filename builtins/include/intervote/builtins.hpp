#pragma once

#include "intervote/io/registry.hpp"

namespace intervote {

// Adds the kinds of every solver library this build has, each through its own registration
// function (intervote::cgal::register_kinds: the restriction kind "polygon";
// intervote::nlopt::register_kinds: "where" and the point selector "consensus"); nothing in a
// build without them. Link intervote::builtins.
void register_solvers(Registry& registry);
// The core's kinds (register_core) and every solver's (register_solvers), built once: what the
// intervote program, its fuzzer and a test of "every kind" read scenarios with.
const Registry& builtin_registry();

}  // namespace intervote
