#pragma once

// What the module's translation units share: Python values <-> JSON, the reader of every kind
// this build has, the objects a decision is made of, and the registration of each unit's part.
#include <memory>
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/behavior.hpp"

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

// A domain is shared by everything made for it (restrictions hold it).
struct PyDomain {
  std::shared_ptr<const Domain> domain;
};

struct PyRestriction {
  RestrictionPtr restriction;
  std::shared_ptr<const Domain> domain;  // the one it was made for
};

// A behaviour, and the domain its restrictions were made for (null: it has none).
struct PyBehavior {
  Behavior behavior;
  std::shared_ptr<const Domain> domain;
};

// Whether two domains have the same components (the same object, or equal ones made apart).
bool same_domain(const Domain& a, const Domain& b);
// A box as a tuple of (lo, hi), one a component.
py::tuple box_tuple(const Box& b);
// A point: a dict by component name (every component required) or a sequence in domain order
// (a tuple, a list, a NumPy array); InputError on `field` or a key below it.
Point read_point(const Domain& d, py::handle v, const std::string& field);

// behaviors.cpp: Component, Domain, Alternative, Restriction, Behavior, kinds().
void add_behaviors(py::module_& m);
// decisions.cpp: Options, ActionSelector, Decision.
void add_decisions(py::module_& m);

}  // namespace intervote::python
