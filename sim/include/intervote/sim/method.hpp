#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/options.hpp"

namespace intervote::sim {

// AvoidObstacle's restriction (docs/design.md §6): box, the paper's heading sector × speeds from
// the obstacle's near distance; exact, the coupled set of (speed, heading) whose move ends in the
// obstacle's cell (a nonlinear restriction of intervote::nlopt); polygon, that set enclosed in
// a polygon within 2^-5 of speed (intervote::cgal, applied exactly by the linear route).
enum class RestrictionForm { box, exact, polygon };
// What a discrete AvoidObstacle proposes: one heading (the bound of the obstacle's sector nearer
// the current heading), or both bounds (no-indiff-2). Interval proposals are one arc either way.
enum class AvoidProposals { one, bounds };

// A method of the experiment, as data: the core's options (alternative form, indifference,
// transform before the vote, preference, rule, point selection, ...) and what the simulator adds.
struct Method {
  std::string name;
  Options options;
  AvoidProposals avoid = AvoidProposals::one;
  RestrictionForm restriction = RestrictionForm::box;
};

// The paper's six (no-indiff-1, no-indiff-2, product, median-before, median-after,
// one-of-result), then exact-median-before, exact-median-after, exact-one-of-result, the same
// three with polygon-, then the core's baselines (priority, fusion, context-steering, damn).
std::vector<std::string> builtin_method_names();
// The six of the paper's Table 2, the default experiment.
std::vector<std::string> paper_method_names();
// A built-in method; throws InputError on `field` naming the unknown name and the known ones.
// A baseline method decides with simulator_registry()'s arbiter of that name.
Method method_by_name(std::string_view name, const std::string& field = "method");

// `base` with the simulator's defaults for the baselines that name behaviours: priority's
// `order` is priority_order() (behaviors.hpp: AvoidObstacle over TowardGoal over Inertia over
// GoFast). Methods are read with it, so "baseline": "priority" ranks the simulator's behaviours.
Registry simulator_registry(Registry base = core_registry());

// Whether this build can run the method (the exact restriction needs intervote::nlopt, the
// polygon one intervote::cgal).
bool available(const Method& m);
// Throws InputError("method", ...) naming the method when this build cannot run it.
void require_available(const Method& m);

// A method written in JSON (docs/simulator.md): {"name": ..., "preset": a built-in method,
// "restriction": "box"|"polygon"|"exact", "avoid": "one"|"bounds", and any of the core's option
// keys "alternatives", "indifference", "before", "split", "agenda_cap", "preference", "vote",
// "select"}. The preset gives the starting point (the core's defaults without one); the other
// keys override it. A string is a built-in name. Throws InputError naming the offending key.
// `reader` reads the core's option keys with its registry (under simulator_registry()'s
// defaults): a bare one knows the core's point selectors; one with a solver's registered
// (builtin_registry(), intervote::nlopt::register_kinds: "consensus") knows those too.
Method read_method(const nlohmann::json& j, const std::string& field = "method",
                   const ScenarioReader& reader = ScenarioReader{});
// An array of methods (objects or built-in names); names must be distinct, and a written method
// may not take a built-in's name.
std::vector<Method> read_methods(const nlohmann::json& j, const std::string& field = "methods",
                                 const ScenarioReader& reader = ScenarioReader{});
// Every field of the method, resolved, in the form read_method reads: the vote's rule with "ties"
// and "approval" and the selector with "sigma" and "budget" always (the defaults where the
// object has no such parameter), their other parameters where they differ from the default,
// and the baseline by name when its parameters are its defaults, else as {"name", parameters}.
nlohmann::ordered_json to_json(const Method& m);

std::string_view to_string(RestrictionForm f);
std::string_view to_string(AvoidProposals a);
RestrictionForm parse_restriction_form(std::string_view s, const std::string& field);
AvoidProposals parse_avoid_proposals(std::string_view s, const std::string& field);

}  // namespace intervote::sim
