#include "intervote/sim/method.hpp"

#include <algorithm>
#include <array>
#include <set>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/sim/behaviors.hpp"

namespace intervote::sim {

using json_in::element;
using json_in::member;
using nlohmann::json;

namespace {

// AvoidObstacle's restriction forms: the name a method writes, the prefix of the built-in
// methods that use it, and the solver it needs.
struct Form {
  RestrictionForm form;
  std::string_view name;
  std::string_view prefix;   // empty: the paper's methods
  std::string_view library;  // empty: the core's
  std::string_view package;
  bool (*available)();
};
constexpr bool always() {
  return true;
}
constexpr std::array<Form, 3> kForms{{
    {RestrictionForm::box, "box", "", "", "", always},
    {RestrictionForm::polygon, "polygon", "polygon-", "intervote::cgal", "CGAL",
     polygon_restriction_available},
    {RestrictionForm::exact, "exact", "exact-", "intervote::nlopt", "NLopt",
     exact_restriction_available},
}};

const Form& form_of(RestrictionForm f) {
  for (const Form& x : kForms)
    if (x.form == f) return x;
  return kForms[0];
}

// The core's kinds under the simulator's defaults, built once.
const Registry& simulator_core() {
  static const Registry r = simulator_registry();
  return r;
}

std::string known_names() {
  std::string known;
  for (const std::string& n : builtin_method_names())
    known += (known.empty() ? "" : ", ") + n;
  return known;
}

bool is_builtin(std::string_view name) {
  for (const std::string& n : builtin_method_names())
    if (n == name) return true;
  return false;
}

}  // namespace

std::vector<std::string> paper_method_names() {
  std::vector<std::string> out;
  for (std::string_view n : preset_names())
    out.emplace_back(n);
  return out;
}

std::vector<std::string> builtin_method_names() {
  std::vector<std::string> out = paper_method_names();
  for (const Form& f : kForms)
    if (!f.prefix.empty())
      for (const char* n : {"median-before", "median-after", "one-of-result"})
        out.push_back(std::string(f.prefix) + n);
  for (const ArbiterEntry& e : core_registry().arbiters.entries())
    out.push_back(e.name);
  return out;
}

Registry simulator_registry(Registry base) {
  if (const ArbiterEntry* priority = base.arbiters.find("priority")) {
    ArbiterEntry entry = *priority;
    for (ParameterSpec& s : entry.parameters)
      if (s.key == "order") {
        s.value = priority_order();
        s.description += "; in the simulator " + intervote::to_string(s.value);
      }
    base.arbiters.add(std::move(entry));
  }
  return base;
}

Method method_by_name(std::string_view name, const std::string& field) {
  if (!is_builtin(name))
    throw InputError(field, "unknown method '" + std::string(name) + "' (" + known_names() + ")");
  Method m;
  m.name = std::string(name);
  std::string_view preset_name = name;
  for (const Form& f : kForms)
    if (!f.prefix.empty() && name.starts_with(f.prefix)) {
      preset_name.remove_prefix(f.prefix.size());
      m.restriction = f.form;
    }
  // A baseline decides on the interval proposals of median-after, without a vote.
  const bool baseline = simulator_core().arbiters.find(preset_name) != nullptr;
  m.options = preset(baseline ? "median-after" : preset_name, field);
  if (baseline) m.options.baseline = simulator_core().make_arbiter(preset_name, {}, field);
  if (preset_name == "no-indiff-2") m.avoid = AvoidProposals::bounds;
  return m;
}

bool available(const Method& m) {
  return form_of(m.restriction).available();
}

void require_available(const Method& m) {
  if (available(m)) return;
  const Form& f = form_of(m.restriction);
  throw InputError("method", "'" + m.name + "' uses the " + std::string(f.name) +
                                 " restriction, which needs " + std::string(f.library) +
                                 "; this build has none (configure with " + std::string(f.package) +
                                 ")");
}

namespace {

// read_method with a reader already under the simulator's defaults.
Method read_simulator_method(const json& j, const std::string& field,
                             const ScenarioReader& reader) {
  if (j.is_string()) return method_by_name(j.get<std::string>(), field);
  json_in::expect_object(j, field,
                         {"name", "preset", "restriction", "avoid", "alternatives", "indifference",
                          "before", "split", "fallback", "baseline", "agenda_cap", "preference",
                          "vote", "select", "median_whole_circle"});
  auto f = [&](const char* key) { return member(field, key); };
  if (!j.contains("name")) throw InputError(f("name"), "is required");
  const std::string name = json_in::string(j["name"], f("name"));
  if (name.empty()) throw InputError(f("name"), "must not be empty");
  Method m;
  if (j.contains("preset"))
    m = method_by_name(json_in::string(j["preset"], f("preset")), f("preset"));
  m.name = name;
  if (j.contains("restriction"))
    m.restriction = parse_restriction_form(json_in::string(j["restriction"], f("restriction")),
                                           f("restriction"));
  if (j.contains("avoid"))
    m.avoid = parse_avoid_proposals(json_in::string(j["avoid"], f("avoid")), f("avoid"));
  // The episode seeds every decision itself (one seed a step, from the run's seed).
  if (j.contains("vote") && j["vote"].is_object() && j["vote"].contains("seed"))
    throw InputError(member(f("vote"), "seed"),
                     "is set by the episode, one a step from the run's seed");
  m.options = reader.read_options(j, field, m.options);
  return m;
}

}  // namespace

Method read_method(const json& j, const std::string& field, const ScenarioReader& reader) {
  return read_simulator_method(j, field, ScenarioReader(simulator_registry(reader.registry())));
}

std::vector<Method> read_methods(const json& j, const std::string& field,
                                 const ScenarioReader& reader) {
  json_in::expect_array(j, field);
  const ScenarioReader simulator(simulator_registry(reader.registry()));
  std::vector<Method> out;
  std::set<std::string, std::less<>> names;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string f = element(field, i);
    Method m = read_simulator_method(j[i], f, simulator);
    if (j[i].is_object() && is_builtin(m.name))
      throw InputError(member(f, "name"),
                       "'" + m.name + "' is a built-in method; give yours another name");
    if (!names.insert(m.name).second)
      throw InputError(j[i].is_object() ? member(f, "name") : f,
                       "method '" + m.name + "' given twice");
    out.push_back(std::move(m));
  }
  return out;
}

namespace {

template <class Made>
nlohmann::ordered_json name_of(const Made* object) {
  return object ? nlohmann::ordered_json(std::string(object->name())) : nullptr;
}

// The object's parameter `key`, else the default of the first entry that declares it.
template <class Made>
nlohmann::ordered_json parameter_or_default(const Catalogue<ObjectEntry<Made>>& c,
                                            const Made* object, std::string_view key) {
  if (object)
    if (const Parameters p = object->parameters(); const ParameterValue* v = p.find(key))
      return intervote::to_json(*v);
  for (const ObjectEntry<Made>& e : c.entries())
    if (const ParameterSpec* s = find_parameter(e, key)) return intervote::to_json(s->value);
  return nullptr;
}

// Whether each of the object's parameters is its entry's default.
template <class Made>
bool at_defaults(const Catalogue<ObjectEntry<Made>>& c, const Made& object,
                 std::initializer_list<std::string_view> skip = {}) {
  const ObjectEntry<Made>* entry = c.find(object.name());
  for (const Parameter& p : object.parameters()) {
    if (std::find(skip.begin(), skip.end(), p.name) != skip.end()) continue;
    const ParameterSpec* s = entry ? find_parameter(*entry, p.name) : nullptr;
    if (s == nullptr || s->value != p.value) return false;
  }
  return true;
}

// The object's parameters but `skip`, where they differ from its entry's defaults.
template <class Made>
void add_other_parameters(nlohmann::ordered_json& j, const Catalogue<ObjectEntry<Made>>& c,
                          const Made* object, std::initializer_list<std::string_view> skip) {
  if (!object || at_defaults(c, *object, skip)) return;
  for (const Parameter& p : object->parameters())
    if (std::find(skip.begin(), skip.end(), p.name) == skip.end())
      j[p.name] = intervote::to_json(p.value);
}

// "" for the vote, the name for a baseline at its defaults, else {"name", parameters}.
nlohmann::ordered_json baseline_json(const Arbiter* a) {
  if (!a) return "";
  if (at_defaults(simulator_core().arbiters, *a)) return std::string(a->name());
  nlohmann::ordered_json j = {{"name", std::string(a->name())}};
  for (const Parameter& p : a->parameters())
    j[p.name] = intervote::to_json(p.value);
  return j;
}

}  // namespace

nlohmann::ordered_json to_json(const Method& m) {
  const Options& o = m.options;
  nlohmann::ordered_json j;
  j["name"] = m.name;
  j["restriction"] = to_string(m.restriction);
  j["avoid"] = to_string(m.avoid);
  j["alternatives"] = to_string(o.alternatives);
  j["indifference"] = to_string(o.indifference);
  j["before"] = to_string(o.before);
  j["median_whole_circle"] = to_string(o.median_whole_circle);
  j["split"] = to_string(o.split);
  j["fallback"] = o.fallback;
  j["baseline"] = baseline_json(o.baseline.get());
  j["agenda_cap"] = o.agenda_cap;
  j["preference"] = {{"measure", to_string(o.preference.measure)},
                     {"combine", to_string(o.preference.combine)},
                     {"scale", to_string(o.preference.scale)}};
  const Registry& r = simulator_core();
  const VotingRule* rule = o.vote.rule.get();
  const PointSelector* selector = o.select.method.get();
  j["vote"] = {{"rule", name_of(rule)},
               {"ties", parameter_or_default(r.rules, rule, "ties")},
               {"tiebreak", to_string(o.vote.tiebreak)},
               {"approval", parameter_or_default(r.rules, rule, "approval")},
               {"clones", to_string(o.vote.clones)}};
  add_other_parameters(j["vote"], r.rules, rule, {"ties", "approval"});
  j["select"] = {{"method", name_of(selector)},
                 {"sigma", parameter_or_default(r.selectors, selector, "sigma")},
                 {"budget", parameter_or_default(r.selectors, selector, "budget")}};
  add_other_parameters(j["select"], r.selectors, selector, {"sigma", "budget"});
  return j;
}

std::string_view to_string(RestrictionForm f) {
  return form_of(f).name;
}

std::string_view to_string(AvoidProposals a) {
  return a == AvoidProposals::one ? "one" : "bounds";
}

RestrictionForm parse_restriction_form(std::string_view s, const std::string& field) {
  for (const Form& f : kForms)
    if (s == f.name) return f.form;
  throw InputError(field,
                   "unknown restriction form '" + std::string(s) + "' (box, polygon, exact)");
}

AvoidProposals parse_avoid_proposals(std::string_view s, const std::string& field) {
  if (s == "one") return AvoidProposals::one;
  if (s == "bounds") return AvoidProposals::bounds;
  throw InputError(field, "unknown AvoidObstacle proposal '" + std::string(s) + "' (one, bounds)");
}

}  // namespace intervote::sim
