#pragma once

// What the module's two translation units share: Python values <-> JSON, the reader of every
// kind this build has, and the registration of the library's objects.
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "intervote/io/scenario.hpp"

namespace intervote::python {

namespace py = pybind11;

// A Python value (dict with str keys, list, tuple or other sequence, str, int, float, bool, None)
// as JSON, as json.dumps would write it. InputError on the path of a value of another type (a
// dict under `field`, e.g. "behaviors[0].propose.speed"), LimitError past json_in::kMaxDepth.
nlohmann::json from_python(py::handle value, const std::string& field);
// JSON as Python values: objects as dicts in their order, integers as int, others as float,
// as json.loads would read the JSON text.
py::object to_python(const nlohmann::ordered_json& j);

// The scenario reader of the module: every kind this build has (intervote::builtins), as the
// `intervote` program reads scenarios.
const ScenarioReader& reader();

// Component, Domain, Alternative, Restriction, Behavior, Options, ActionSelector, Decision.
void add_objects(py::module_& m);

}  // namespace intervote::python
