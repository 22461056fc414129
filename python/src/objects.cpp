// The library's objects in Python, for a loop of decisions in one process: Component, Domain,
// Alternative, Restriction, Behavior, Options, ActionSelector and the Decision it returns.
// Restrictions and options are read by the scenario reader, so every kind of the build exists
// here and the values mean what they mean in a scenario file.
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "convert.hpp"
#include "intervote/arbiter/arbiter.hpp"
#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace intervote::python {

namespace {

using namespace pybind11::literals;
using nlohmann::json;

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

struct PyOptions {
  Options options;
};

struct PySelector {
  std::shared_ptr<const ActionSelector> selector;
};

// What to_json needs besides the decision: the domain, the behaviours' names, the options.
struct PyDecision {
  Decision decision;
  std::shared_ptr<const Domain> domain;
  std::vector<std::string> names;
  Options options;
};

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

py::tuple point_tuple(const Point& p) {
  py::tuple t(p.size());
  for (std::size_t c = 0; c < p.size(); ++c)
    t[c] = p[c];
  return t;
}

// A point: a dict by component name (every component required) or a sequence in domain order.
// A value on a circular component is wrapped onto the circle as a scenario file's is
// (heading 360 is 0); the range is checked by the library.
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

py::list agenda_of(const PyDecision& d) {
  py::list out;
  for (std::size_t i = 0; i < d.decision.agenda.size(); ++i) {
    const AgendaItem& a = d.decision.agenda[i];
    py::dict e;
    e["id"] = i;
    e["behavior"] = a.behavior;
    e["from"] = d.names[a.behavior];
    e["proposal"] = a.proposal;
    e["piece"] = a.piece;
    e["hull"] = box_tuple(a.hull);
    e["kind"] = std::string(a.region->kind());
    out.append(std::move(e));
  }
  return out;
}

py::dict to_dict(const PyDecision& d) {
  Scenario s;
  s.domain = d.domain;
  s.options = d.options;
  for (const std::string& n : d.names)
    s.behaviors.push_back(Behavior{n, {}, {}});
  return to_python(to_json(s, d.decision));
}

PyDecision decide(const PySelector& s, const std::vector<const PyBehavior*>& behaviors,
                  py::handle current, std::optional<std::uint64_t> seed) {
  const ActionSelector& selector = *s.selector;
  const Domain& d = selector.domain();
  PyDecision out;
  out.domain = selector.domain_ptr();
  out.options = selector.options();
  std::vector<Behavior> bs;
  bs.reserve(behaviors.size());
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    if (behaviors[b] == nullptr) throw InputError(element("behaviors", b), "is None");
    if (behaviors[b]->domain && !same_domain(*behaviors[b]->domain, d))
      throw InputError(member(element("behaviors", b), "restrictions"),
                       "made for another domain than the selector's");
    bs.push_back(behaviors[b]->behavior);
    out.names.push_back(behaviors[b]->behavior.name);
  }
  std::optional<Point> at;
  if (!current.is_none()) at = read_point(d, current, "current");
  {
    py::gil_scoped_release release;
    thread_local Workspace workspace;  // one per thread: decisions in a loop reuse its buffers
    out.decision = selector.decide(bs, at, seed ? *seed : selector.options().vote.seed, workspace);
  }
  return out;
}

template <class Made>
py::list names_of(const Catalogue<ObjectEntry<Made>>& c) {
  py::list out;
  for (const auto& e : c.entries())
    out.append(e.name);
  return out;
}

}  // namespace

void add_objects(py::module_& m) {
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
             if (py::isinstance<Alternative>(proposals))
               b.behavior.proposals.push_back(proposals.cast<Alternative>());
             else if (!proposals.is_none())
               b.behavior.proposals = proposals.cast<std::vector<Alternative>>();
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
      .def_property_readonly("soft", [](const PyBehavior& b) { return b.behavior.soft; });

  py::class_<PyOptions>(m, "Options",
                        "The decision's options as a scenario's keys: Options({...}) or "
                        "Options(method=\"median-after\", vote={\"tiebreak\": \"first\"}, ...); "
                        "\"method\" a preset of the paper's (presets()), the others over it.")
      .def(py::init([](py::handle settings, const py::kwargs& keywords) {
             py::dict all;
             if (!settings.is_none()) {
               if (!PyDict_Check(settings.ptr()))
                 throw InputError("options", "expected a dict of options");
               all = py::dict(settings.cast<py::dict>());
             }
             for (const auto& [k, v] : keywords)
               all[k] = v;
             const json j = from_python(all, "");
             json_in::expect_object(
                 j, "",
                 {"method", "alternatives", "indifference", "before", "split", "fallback",
                  "agenda_cap", "preference", "vote", "select", "baseline"});
             Options base;
             if (j.contains("method"))
               base = preset(json_in::string(j["method"], "method"), "method");
             return PyOptions{reader().read_options(j, "", base)};
           }),
           "settings"_a = py::none())
      .def_property_readonly(
          "alternatives",
          [](const PyOptions& o) { return std::string(to_string(o.options.alternatives)); })
      .def_property_readonly(
          "indifference",
          [](const PyOptions& o) { return std::string(to_string(o.options.indifference)); })
      .def_property_readonly(
          "before", [](const PyOptions& o) { return std::string(to_string(o.options.before)); })
      .def_property_readonly(
          "split", [](const PyOptions& o) { return std::string(to_string(o.options.split)); })
      .def_property_readonly("fallback", [](const PyOptions& o) { return o.options.fallback; })
      .def_property_readonly("agenda_cap", [](const PyOptions& o) { return o.options.agenda_cap; })
      .def_property_readonly(
          "rule", [](const PyOptions& o) { return std::string(o.options.vote.rule->name()); })
      .def_property_readonly(
          "select", [](const PyOptions& o) { return std::string(o.options.select.method->name()); })
      .def_property_readonly(
          "baseline",
          [](const PyOptions& o) {
            return o.options.baseline ? py::object(py::str(std::string(o.options.baseline->name())))
                                      : py::object(py::none());
          })
      .def_property_readonly("seed", [](const PyOptions& o) { return o.options.vote.seed; });

  py::class_<PySelector>(m, "ActionSelector",
                         "Algorithm 1 of the paper: ActionSelector(domain, options).decide("
                         "behaviors, current=None, seed=None). Holds no state between decisions; "
                         "decide releases the GIL, so threads decide in parallel.")
      .def(py::init([](const PyDomain& d, const PyOptions& o) {
             return PySelector{std::make_shared<const ActionSelector>(d.domain, o.options)};
           }),
           "domain"_a, "options"_a = PyOptions{})
      .def_property_readonly("domain",
                             [](const PySelector& s) { return PyDomain{s.selector->domain_ptr()}; })
      .def_property_readonly("options",
                             [](const PySelector& s) { return PyOptions{s.selector->options()}; })
      .def("decide", &decide, "behaviors"_a, "current"_a = py::none(), "seed"_a = py::none(),
           "One decision: the behaviours in order, the current action (a dict by component "
           "name or a sequence in domain order, or None), the seed of the decision's generator "
           "(None: the options' vote seed).");

  py::class_<PyDecision>(m, "Decision",
                         "Everything one decision produced; to_dict() is what `intervote decide` "
                         "prints.")
      .def_property_readonly("agenda", &agenda_of)
      .def_property_readonly("ballots",
                             [](const PyDecision& d) {
                               std::vector<Ballot::Groups> out;
                               for (const Ballot& b : d.decision.ballots)
                                 out.push_back(b.order());
                               return out;
                             })
      .def_property_readonly("measures", [](const PyDecision& d) { return d.decision.measures; })
      .def_property_readonly("scores", [](const PyDecision& d) { return d.decision.scores; })
      .def_property_readonly("winner", [](const PyDecision& d) { return d.decision.winner; })
      .def_property_readonly("action",
                             [](const PyDecision& d) {
                               return d.decision.action
                                          ? py::object(point_tuple(*d.decision.action))
                                          : py::object(py::none());
                             })
      .def_property_readonly(
          "vetoes",
          [](const PyDecision& d) {
            py::list out;
            for (const Veto& v : d.decision.vetoes)
              out.append(py::dict("behavior"_a = v.behavior, "restriction"_a = v.restriction,
                                  "removed"_a = v.removed));
            return out;
          })
      .def_property_readonly("undecided", [](const PyDecision& d) { return d.decision.undecided; })
      .def_property_readonly("fallback", [](const PyDecision& d) { return d.decision.fallback; })
      .def_property_readonly("locked", [](const PyDecision& d) { return d.decision.locked(); })
      .def("to_dict", &to_dict, "The decision as `intervote decide` prints it.");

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
