// The decision in Python: Options, ActionSelector and the Decision it returns. decide()
// releases the GIL and decides on a workspace of its thread's, as a loop of decisions should.
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace intervote::python {

namespace {

using namespace pybind11::literals;
using nlohmann::json;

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

py::tuple point_tuple(const Point& p) {
  py::tuple t(p.size());
  for (std::size_t c = 0; c < p.size(); ++c)
    t[c] = p[c];
  return t;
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

}  // namespace

void add_decisions(py::module_& m) {
  py::class_<PyOptions>(
      m, "Options",
      "The decision's options as a scenario's keys: Options({...}) or "
      "Options(method=\"median-after\", vote={\"tiebreak\": \"first\"}, ...); "
      "\"method\" a preset of the paper's (kinds()[\"presets\"]), the others over it.")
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
      .def("to_dict", &to_dict, "The decision as `intervote decide` prints it.")
      .def("__repr__", [](const PyDecision& d) {
        const Decision& x = d.decision;
        return "<intervote.Decision " + std::to_string(x.agenda.size()) + " agenda entries, " +
               (x.winner ? "winner " + std::to_string(*x.winner) + ", " : std::string()) +
               (x.action ? "action " + py::repr(point_tuple(*x.action)).cast<std::string>()
                         : std::string("locked")) +
               ">";
      });
}

}  // namespace intervote::python
