// What the behaviours of a decision say, in Python: Component, Domain, Alternative, Restriction,
// Behavior (decisions.cpp has the rest). Alternatives and restrictions are read by the scenario
// reader, so every kind of the build exists here and the values mean what they mean in a
// scenario file.
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"

namespace intervote::python {

using namespace pybind11::literals;
using nlohmann::json;

bool same_domain(const Domain& a, const Domain& b) {
  if (&a == &b) return true;
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].min != b[i].min || a[i].max != b[i].max ||
        a[i].circular != b[i].circular)
      return false;
  return true;
}

py::tuple box_tuple(const Box& b) {
  py::tuple t(b.size());
  for (std::size_t c = 0; c < b.size(); ++c)
    t[c] = py::make_tuple(b[c].lo, b[c].hi);
  return t;
}

// A value on a circular component is wrapped onto the circle as a scenario file's is (heading
// 360 is 0); the range is checked by the library.
Point read_point(const Domain& d, py::handle v, const std::string& field) {
  Point p;
  if (PyDict_Check(v.ptr())) {
    p.assign(d.size(), 0.0);
    std::vector<bool> seen(d.size(), false);
    for (const auto& [key, value] : v.cast<py::dict>()) {
      const std::string f = member(field, py::str(key).cast<std::string>());
      const std::size_t i = d.index(py::str(key).cast<std::string>(), f);
      p[i] = json_in::number(from_python(value, f), f);
      seen[i] = true;
    }
    for (std::size_t i = 0; i < d.size(); ++i)
      if (!seen[i]) throw InputError(member(field, d[i].name), "is required");
  } else {
    const json j = from_python(v, field);
    json_in::expect_array(j, field);
    for (std::size_t i = 0; i < j.size(); ++i)
      p.push_back(json_in::number(j[i], element(field, i)));
    if (p.size() != d.size())
      throw InputError(field, "has " + std::to_string(p.size()) + " values, the domain " +
                                  std::to_string(d.size()));
  }
  for (std::size_t i = 0; i < d.size(); ++i)
    if (p[i] >= d[i].min && p[i] <= d[i].max) p[i] = wrap(d[i], p[i]);
  return p;
}

namespace {

Component read_component(py::handle v, const std::string& field) {
  if (py::isinstance<Component>(v)) return v.cast<Component>();
  const json j = from_python(v, field);
  json_in::expect_object(j, field, {"name", "min", "max", "circular"});
  for (const char* key : {"name", "min", "max"})
    if (!j.contains(key)) throw InputError(member(field, key), "is required");
  Component c;
  c.name = json_in::string(j["name"], member(field, "name"));
  c.min = json_in::number(j["min"], member(field, "min"));
  c.max = json_in::number(j["max"], member(field, "max"));
  if (j.contains("circular"))
    c.circular = json_in::boolean(j["circular"], member(field, "circular"));
  return c;
}

PyRestriction make_restriction(const PyDomain& d, const json& spec) {
  if (spec.is_object() && spec.contains("soft"))
    throw InputError("restriction.soft",
                     "a restriction is soft in its behaviour: Behavior(..., soft=[weights])");
  return {reader().read_restriction(d.domain, spec, "restriction"), d.domain};
}

// {"keep"|"forbid": {kind: spec}}.
PyRestriction restriction_of_kind(const PyDomain& d, const char* kind, json spec, bool keep) {
  return make_restriction(d, json{{keep ? "keep" : "forbid", json{{kind, std::move(spec)}}}});
}

std::string mode_text(const Restriction& r) {
  if (const BoxForm* b = r.as_box()) return b->mode == RestrictionMode::keep ? "keep" : "forbid";
  return "";
}

template <class Made>
py::list names_of(const Catalogue<ObjectEntry<Made>>& c) {
  py::list out;
  for (const auto& e : c.entries())
    out.append(e.name);
  return out;
}

}  // namespace

void add_behaviors(py::module_& m) {
  py::class_<Component>(m, "Component",
                        "One component of the action: linear [min, max], or "
                        "circular with period max - min (a heading).")
      .def(py::init([](std::string name, double min, double max, bool circular) {
             return Component{std::move(name), min, max, circular};
           }),
           "name"_a, "min"_a, "max"_a, "circular"_a = false)
      .def_readonly("name", &Component::name)
      .def_readonly("min", &Component::min)
      .def_readonly("max", &Component::max)
      .def_readonly("circular", &Component::circular)
      .def("__repr__", [](const Component& c) {
        return "Component(" + py::repr(py::str(c.name)).cast<std::string>() + ", " +
               py::repr(py::float_(c.min)).cast<std::string>() + ", " +
               py::repr(py::float_(c.max)).cast<std::string>() +
               (c.circular ? ", circular=True)" : ")");
      });

  py::class_<PyDomain>(m, "Domain",
                       "The action space: Domain([Component(...) or {name, min, max, circular}, "
                       "...]), as a scenario's \"domain\".")
      .def(py::init([](const py::sequence& components) {
             std::vector<Component> cs;
             for (std::size_t i = 0; i < components.size(); ++i)
               cs.push_back(read_component(components[i], element("domain", i)));
             return PyDomain{std::make_shared<const Domain>(std::move(cs))};
           }),
           "components"_a)
      .def("__len__", [](const PyDomain& d) { return d.domain->size(); })
      .def_property_readonly("components", [](const PyDomain& d) { return d.domain->components(); })
      .def_property_readonly("names",
                             [](const PyDomain& d) {
                               std::vector<std::string> out;
                               for (const Component& c : d.domain->components())
                                 out.push_back(c.name);
                               return out;
                             })
      .def(
          "index",
          [](const PyDomain& d, const std::string& name) { return d.domain->index(name, name); },
          "name"_a, "The position of a component (InputError if none has that name).")
      .def("__repr__",
           [](const PyDomain& d) {
             return "Domain(" + py::repr(py::cast(d.domain->components())).cast<std::string>() +
                    ")";
           })
      .def("__eq__",
           [](const PyDomain& a, const PyDomain& b) { return same_domain(*a.domain, *b.domain); });

  py::class_<Alternative>(m, "Alternative",
                          "What a behaviour proposes: Alternative(domain, {\"speed\": [1, 3], "
                          "\"heading\": 30}) as a scenario's \"propose\"; components not named, "
                          "or \"any\", are indifference.")
      .def(py::init([](const PyDomain& d, py::handle bounds) {
             const json j = from_python(bounds, "propose");
             return Alternative::from_bounds(
                 *d.domain, json_in::named_bounds(*d.domain, j, "propose", true), "propose");
           }),
           "domain"_a, "bounds"_a)
      .def_static(
          "any", [](const PyDomain& d) { return Alternative::any(*d.domain); }, "domain"_a,
          "Indifference on every component.")
      .def_property_readonly("box", [](const Alternative& a) { return box_tuple(a.box); })
      .def_property_readonly("indifferent", [](const Alternative& a) {
        return std::vector<bool>(a.indifferent.begin(), a.indifferent.end());
      });

  py::class_<PyRestriction>(m, "Restriction",
                            "A feasible set kept or a forbidden set: Restriction(domain, "
                            "{\"forbid\": {KIND: spec}}) as in a scenario's \"restrict\" "
                            "(kinds()[\"restrictions\"] lists this build's), or one of the "
                            "static constructors.")
      .def(py::init([](const PyDomain& d, py::handle spec) {
             return make_restriction(d, from_python(spec, "restriction"));
           }),
           "domain"_a, "spec"_a)
      .def_static(
          "box",
          [](const PyDomain& d, py::handle bounds, bool keep) {
            return restriction_of_kind(d, "box", from_python(bounds, "restriction.box"), keep);
          },
          "domain"_a, "bounds"_a, "keep"_a = false,
          "A box by named bounds, {\"heading\": [40, 80]}; components not named are unrestricted.")
      .def_static(
          "polygon",
          [](const PyDomain& d, std::vector<std::string> over, py::handle points, py::handle holes,
             bool keep) {
            json spec{{"over", std::move(over)}, {"points", from_python(points, "points")}};
            if (!holes.is_none()) spec["holes"] = from_python(holes, "holes");
            return restriction_of_kind(d, "polygon", std::move(spec), keep);
          },
          "domain"_a, "over"_a, "points"_a, "holes"_a = py::none(), "keep"_a = false,
          "A polygon over two components, points [[x, y], ...] (intervote::cgal).")
      .def_static(
          "where",
          [](const PyDomain& d, const std::string& predicate, bool keep) {
            return restriction_of_kind(d, "where", predicate, keep);
          },
          "domain"_a, "predicate"_a, "keep"_a = false,
          "A predicate over the components, e.g. \"speed * tan(heading * _pi / 180) < 10\" "
          "(intervote::nlopt).")
      .def_static(
          "linear",
          [](const PyDomain& d, py::handle halfspaces, bool keep) {
            return restriction_of_kind(d, "linear", from_python(halfspaces, "linear"), keep);
          },
          "domain"_a, "halfspaces"_a, "keep"_a = false,
          "A conjunction of half-spaces [{\"a\": {\"speed\": 1}, \"le\": 2}, ...] "
          "(intervote::linear).")
      .def_property_readonly(
          "kind", [](const PyRestriction& r) { return std::string(r.restriction->kind()); })
      .def(
          "admits",
          [](const PyRestriction& r, py::handle point) {
            return r.restriction->admits(read_point(*r.domain, point, "point"));
          },
          "point"_a, "Whether the point is in the closure of the feasible set.")
      .def("__repr__", [](const PyRestriction& r) {
        const std::string mode = mode_text(*r.restriction);
        return "<intervote.Restriction " + std::string(r.restriction->kind()) +
               (mode.empty() ? "" : " " + mode) + ">";
      });

  py::class_<PyBehavior>(m, "Behavior",
                         "A concurrent behaviour: its name, what it proposes (an Alternative, a "
                         "list of them, or None), its restrictions, and soft weights (soft[k] > "
                         "0: restrictions[k] may be violated by the empty-agenda fallback).")
      .def(py::init([](std::string name, py::handle proposals,
                       const std::vector<PyRestriction>& restrictions, std::vector<double> soft) {
             if (name.empty()) throw InputError("name", "must not be empty");
             PyBehavior b;
             b.behavior.name = std::move(name);
             try {
               if (py::isinstance<Alternative>(proposals))
                 b.behavior.proposals.push_back(proposals.cast<Alternative>());
               else if (!proposals.is_none())
                 b.behavior.proposals = proposals.cast<std::vector<Alternative>>();
             } catch (const py::cast_error&) {
               throw InputError("proposals", "expected an Alternative, a list of them or None");
             }
             for (std::size_t k = 0; k < restrictions.size(); ++k) {
               if (b.domain && !same_domain(*b.domain, *restrictions[k].domain))
                 throw InputError(element("restrictions", k),
                                  "made for another domain than restrictions[0]");
               b.domain = restrictions[k].domain;
               b.behavior.restrictions.push_back(restrictions[k].restriction);
             }
             if (soft.size() > restrictions.size())
               throw InputError("soft", "more weights than restrictions");
             for (std::size_t k = 0; k < soft.size(); ++k)
               if (!(soft[k] >= 0) || soft[k] > 1e308)
                 throw InputError(element("soft", k), "must be 0 (hard) or a positive weight");
             b.behavior.soft = std::move(soft);
             return b;
           }),
           "name"_a, "proposals"_a = py::none(), "restrictions"_a = std::vector<PyRestriction>{},
           "soft"_a = std::vector<double>{})
      .def_property_readonly("name", [](const PyBehavior& b) { return b.behavior.name; })
      .def_property_readonly("proposals", [](const PyBehavior& b) { return b.behavior.proposals; })
      .def_property_readonly("restrictions",
                             [](const PyBehavior& b) {
                               std::vector<PyRestriction> out;
                               for (const RestrictionPtr& r : b.behavior.restrictions)
                                 out.push_back({r, b.domain});
                               return out;
                             })
      .def_property_readonly("soft", [](const PyBehavior& b) { return b.behavior.soft; })
      .def("__repr__", [](const PyBehavior& b) {
        return "<intervote.Behavior " + py::repr(py::str(b.behavior.name)).cast<std::string>() +
               ": " + std::to_string(b.behavior.proposals.size()) + " proposals, " +
               std::to_string(b.behavior.restrictions.size()) + " restrictions>";
      });

  m.def(
      "kinds",
      [] {
        const Registry& r = builtin_registry();
        py::list restrictions;
        for (const RestrictionKind& k : r.restrictions.entries())
          restrictions.append(k.name);
        py::list presets;
        for (std::string_view n : preset_names())
          presets.append(std::string(n));
        return py::dict("restrictions"_a = restrictions, "rules"_a = names_of(r.rules),
                        "selectors"_a = names_of(r.selectors), "baselines"_a = names_of(r.arbiters),
                        "presets"_a = presets);
      },
      "What this build knows by name: restriction kinds, voting rules, point selectors, "
      "baselines and the paper's presets (Options(method=...)).");
}

}  // namespace intervote::python
