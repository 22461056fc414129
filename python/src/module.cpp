// The Python module `intervote` (docs/python.md): its errors, decide() on a scenario as the
// `intervote decide` program prints it, experiment() as `intervote experiment` runs it; the
// library's objects are behaviors.cpp's and decisions.cpp's.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "intervote/builtins.hpp"
#include "intervote/draw/decision_svg.hpp"
#include "intervote/error.hpp"
#include "intervote/experiment/setup.hpp"
#include "intervote/experiment/store.hpp"
#include "intervote/experiment/summary.hpp"
#include "intervote/experiment/sweep.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/io/region_json.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/version.hpp"

namespace intervote::python {

namespace {

using namespace pybind11::literals;
using nlohmann::json;
using nlohmann::ordered_json;

// A Python int as a JSON integer (signed when it fits, else unsigned).
json integer(py::handle i, const std::string& field) {
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow == 0) return static_cast<std::int64_t>(x);
  if (overflow > 0) {
    const unsigned long long u = PyLong_AsUnsignedLongLong(i.ptr());
    if (!PyErr_Occurred()) return static_cast<std::uint64_t>(u);
    PyErr_Clear();
  }
  throw InputError(field, "integer out of the range of 64 bits");
}

json from_python_at(py::handle v, const std::string& field, std::size_t depth) {
  if (depth > json_in::kMaxDepth)
    throw LimitError(field + ": nested deeper than " + std::to_string(json_in::kMaxDepth) +
                     " levels (a list or dict that holds itself?)");
  if (v.is_none()) return nullptr;
  if (PyBool_Check(v.ptr())) return v.ptr() == Py_True;
  if (PyLong_Check(v.ptr())) return integer(v, field);
  if (PyFloat_Check(v.ptr())) return PyFloat_AS_DOUBLE(v.ptr());
  if (PyUnicode_Check(v.ptr())) return v.cast<std::string>();
  if (PyDict_Check(v.ptr())) {
    json out = json::object();
    for (const auto& [key, value] : v.cast<py::dict>()) {
      if (!PyUnicode_Check(key.ptr()))
        throw InputError(field, "a key that is not a str: " + py::repr(key).cast<std::string>());
      const std::string k = key.cast<std::string>();
      out[k] = from_python_at(value, member(field, k), depth + 1);
    }
    return out;
  }
  // Lists, tuples, NumPy arrays.
  if (PySequence_Check(v.ptr()) && !PyBytes_Check(v.ptr()) && !PyByteArray_Check(v.ptr())) {
    json out = json::array();
    const py::sequence s = v.cast<py::sequence>();
    for (std::size_t i = 0; i < s.size(); ++i)
      out.push_back(from_python_at(s[i], element(field, i), depth + 1));
    return out;
  }
  // Other numbers, e.g. NumPy's integers and float32.
  if (PyIndex_Check(v.ptr())) {
    PyObject* i = PyNumber_Index(v.ptr());
    if (i != nullptr) return integer(py::reinterpret_steal<py::object>(i), field);
    PyErr_Clear();
  }
  if (PyNumber_Check(v.ptr())) {
    const double x = PyFloat_AsDouble(v.ptr());
    if (!(x == -1.0 && PyErr_Occurred())) return x;
    PyErr_Clear();
  }
  throw InputError(field, "cannot be read as JSON: a " +
                              py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>());
}

// The module's exception types (created once, at import).
PyObject* error_type = nullptr;
PyObject* input_error_type = nullptr;
PyObject* limit_error_type = nullptr;

py::str text_of(const std::string& s) {
  return py::reinterpret_steal<py::str>(
      PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace"));
}

void raise(PyObject* type, const std::string& what, const std::string* field) {
  py::object e = py::reinterpret_borrow<py::object>(type)(text_of(what));
  e.attr("field") = field != nullptr ? py::object(text_of(*field)) : py::object(py::none());
  // InputError's what() is "field: message".
  const std::string prefix = field != nullptr && !field->empty() ? *field + ": " : "";
  e.attr("message") = text_of(what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  PyErr_SetObject(type, e.ptr());
}

void add_errors(py::module_& m) {
  const auto make = [&](const char* name, const char* doc, py::tuple bases) {
    // Raised from Python (the results reader), an error has these until it sets its own.
    py::dict attributes("field"_a = py::none(), "message"_a = py::none());
    PyObject* t = PyErr_NewExceptionWithDoc(name, doc, bases.ptr(), attributes.ptr());
    if (t == nullptr) throw py::error_already_set();
    m.add_object(std::string(name).substr(std::string("intervote.").size()).c_str(), py::handle(t));
    return t;
  };
  error_type = make("intervote.Error",
                    "Every error of intervote; .field names the offending field (None when the "
                    "error has none), .message says what is wrong with it.",
                    py::make_tuple(py::handle(PyExc_Exception)));
  input_error_type =
      make("intervote.InputError",
           "Invalid input: .field is its path (e.g. 'behaviors[2].propose.heading'), .message "
           "what is wrong; str(e) is 'field: message', as the intervote program prints it.",
           py::make_tuple(py::handle(error_type), py::handle(PyExc_ValueError)));
  limit_error_type = make("intervote.LimitError",
                          "A documented limit was reached (e.g. the agenda cap); .field is None.",
                          py::make_tuple(py::handle(error_type)));
  // This module's own (local) translator. By value: pybind11's translator is a
  // void (*)(std::exception_ptr).
  py::register_local_exception_translator(
      [](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
        try {
          if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
          raise(input_error_type, e.what(), &e.field());
        } catch (const LimitError& e) {
          raise(limit_error_type, e.what(), nullptr);
        } catch (const Error& e) {
          raise(error_type, e.what(), nullptr);
        }
      });
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scenario from a dict, JSON text or a path to a file, as `intervote decide FILE` reads it.
Scenario read_scenario(py::handle scenario) {
  if (PyUnicode_Check(scenario.ptr())) return reader().parse(scenario.cast<std::string>());
  if (PyDict_Check(scenario.ptr())) return reader().read(from_python(scenario, ""));
  if (py::isinstance(scenario, py::module_::import("os").attr("PathLike")))
    return reader().parse(read_text(scenario.cast<std::filesystem::path>()));
  throw InputError("scenario",
                   "expected a dict, a JSON string or a path, not a " +
                       py::str(py::type::handle_of(scenario).attr("__name__")).cast<std::string>());
}

// The scenario's decision, with the GIL released: one workspace per thread, reused from call to
// call as the program's --repeat does.
Decision decide_released(const Scenario& s) {
  py::gil_scoped_release release;
  thread_local Workspace workspace;
  const ActionSelector selector(s.domain, s.options);
  return selector.decide(s.behaviors, s.current, selector.options().vote.seed, workspace);
}

py::dict decide(py::handle scenario, bool regions) {
  const Scenario s = read_scenario(scenario);
  const Decision d = decide_released(s);
  ordered_json out = to_json(s, d);
  if (regions) add_regions(s, d, out);  // as `intervote decide --regions`
  return to_python(out);
}

// `intervote decide FILE --svg OUT` as text: the picture of the scenario's decision.
std::string draw(py::handle scenario, std::optional<std::vector<std::string>> plane, double size,
                 const std::string& title) {
  const Scenario s = read_scenario(scenario);
  draw::SvgOptions options;
  if (plane) {
    if (plane->size() != 2)
      throw InputError("plane",
                       "expected two component names, got " + std::to_string(plane->size()));
    options.plane = std::array<std::string, 2>{(*plane)[0], (*plane)[1]};
  }
  if (!(size > 0) || !std::isfinite(size) || size > 100000)
    throw InputError("size", "must be a positive number of pixels, at most 100000");
  options.size = size;
  options.title = title;
  const Decision d = decide_released(s);
  return draw::decision_svg(s, d, options);
}

std::string number_text(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest, exact
  return {buffer, r.ptr};
}

py::dict summary_row(const std::string& world, const experiment::SummaryRow& r) {
  py::dict d;
  d["world"] = world.empty() ? py::object(py::none()) : py::object(py::str(world));
  d["method"] = r.method;
  d["rate"] = r.rate;
  d["runs"] = r.runs;
  d["success_pct"] = r.success_pct;
  d["mean_steps"] = r.mean_steps;
  d["locked_pct"] = r.locked_pct;
  d["decision_cpu_us"] = r.decision_cpu_us;
  d["smoothness"] = r.smoothness;
  d["clearance"] = r.clearance;
  return d;
}

// `intervote experiment [CONFIG] --db DB [--runs N] [--methods ...] [--rates ...] [--seed S]
// [--jobs N] [--shard K/N] [--trace]`, the keywords for the options.
py::dict run_experiment(const std::filesystem::path& db, py::handle config,
                        std::optional<std::size_t> runs,
                        std::optional<std::vector<std::string>> methods,
                        std::optional<std::vector<double>> rates, std::optional<std::uint64_t> seed,
                        std::size_t jobs, const std::string& shard, bool trace, bool progress) {
  experiment::ExperimentArgs a;
  a.db = db.string();
  std::optional<std::string> text;
  if (PyUnicode_Check(config.ptr()))
    text = config.cast<std::string>();
  else if (PyDict_Check(config.ptr()))
    text = from_python(config, "").dump();
  else if (py::isinstance(config, py::module_::import("os").attr("PathLike")))
    text = read_text(config.cast<std::filesystem::path>());
  else if (!config.is_none())
    throw InputError("config", "expected a dict, a JSON string, a path or None");
  if (runs) {
    if (*runs < 1 || *runs > experiment::kMaxRuns)
      throw InputError(
          "runs", "must be a whole number in [1, " + std::to_string(experiment::kMaxRuns) + "]");
    a.runs = *runs;
    a.runs_given = true;
  }
  if (methods) {
    if (methods->empty()) throw InputError("methods", "no method given");
    for (const std::string& name : *methods)
      a.methods += (a.methods.empty() ? "" : ",") + name;
  }
  if (rates) {
    if (rates->empty()) throw InputError("rates", "no rate given");
    for (double r : *rates)
      a.rates += (a.rates.empty() ? "" : ",") + number_text(r);
  }
  if (seed) {
    a.seed = *seed;
    a.seed_given = true;
  }
  if (jobs < 1) throw InputError("jobs", "must be at least 1");
  a.jobs = jobs;
  a.trace = trace;

  const experiment::ExperimentSetup setup = experiment::read_setup(a, text);
  const experiment::Shard part =
      shard.empty() ? experiment::Shard{} : experiment::parse_shard(shard);
  const auto plans = experiment::make_plans(setup, part);
  experiment::Store store(db);
  experiment::RunnerOptions options;
  options.jobs = jobs;
  options.trace = trace;
  if (!progress) options.progress_style = experiment::ProgressStyle::none;
  experiment::SweepReport report;
  {
    py::gil_scoped_release release;
    report = experiment::run_sweep(store, setup, plans, options);
  }
  py::list rows;
  for (const experiment::World& world : setup.worlds) {
    const auto id = store.find_experiment(world.parameters, setup.seed);
    if (!id) continue;
    for (const experiment::SummaryRow& r : experiment::summarize(store, *id, setup.chosen))
      rows.append(summary_row(world.name, r));
  }
  py::dict out;
  out["db"] = db.string();
  out["computed"] = report.computed;
  out["already_stored"] = report.already_stored;
  out["summary"] = rows;
  out["table"] = experiment::sweep_summary(store, setup);
  return out;
}

}  // namespace

json from_python(py::handle value, const std::string& field) {
  return from_python_at(value, field, 0);
}

py::object to_python(const ordered_json& j) {
  switch (j.type()) {
    case ordered_json::value_t::null:
      return py::none();
    case ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case ordered_json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case ordered_json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case ordered_json::value_t::number_float:
      return py::float_(j.get<double>());
    case ordered_json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case ordered_json::value_t::array: {
      py::list out;
      for (const ordered_json& v : j)
        out.append(to_python(v));
      return out;
    }
    case ordered_json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : j.items())
        out[py::str(key)] = to_python(value);
      return out;
    }
    default:  // binary, discarded: never in the library's output
      throw Error("to_python: a JSON value of an unexpected type");
  }
}

const ScenarioReader& reader() {
  static const ScenarioReader r(builtin_registry());
  return r;
}

}  // namespace intervote::python

PYBIND11_MODULE(_intervote, m) {
  namespace py = pybind11;
  using namespace pybind11::literals;
  using namespace intervote::python;
  m.doc() = "intervote: action selection by voting over continuous alternatives (docs/python.md)";
  m.attr("__version__") = intervote::kVersion;
  add_errors(m);
  m.def("decide", &decide, "scenario"_a, py::kw_only(), "regions"_a = false,
        "One decision on a scenario (a dict, JSON text or a path to a scenario file, "
        "docs/scenario-format.md): the dict `intervote decide FILE` prints, the same keys and "
        "values; regions=True adds each agenda entry's exact region, as `decide --regions`. "
        "Raises InputError naming the field of invalid input, LimitError past a limit.");
  m.def("draw", &draw, "scenario"_a, py::kw_only(), "plane"_a = py::none(), "size"_a = 360.0,
        "title"_a = "",
        "The picture of a scenario's decision as SVG text, as `intervote decide FILE --svg OUT` "
        "draws it (docs/visualisation.md): plane names the two components drawn (required over "
        "more than two), size the plot's side in pixels, title a heading. Raises InputError on "
        "'plane' or 'size'.");
  m.def("experiment", &run_experiment, "db"_a, "config"_a = py::none(), py::kw_only(),
        "runs"_a = py::none(), "methods"_a = py::none(), "rates"_a = py::none(),
        "seed"_a = py::none(), "jobs"_a = 1, "shard"_a = "", "trace"_a = false,
        "progress"_a = false,
        "Runs the grid-world experiment into the SQLite database `db` as `intervote "
        "experiment` does (docs/sweeps.md): config is a dict, JSON text, a path or None (the "
        "paper's setup); runs, methods, rates and seed override it. Stored runs are skipped. "
        "Returns {db, computed, already_stored, summary: [one dict per world, method and "
        "rate], table: the program's summary text}.");
  add_behaviors(m);
  add_decisions(m);
}
