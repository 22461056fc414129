#include "intervote/sim/method.hpp"

#include <algorithm>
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

constexpr std::string_view kExact = "exact-";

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
  for (const char* n : {"median-before", "median-after", "one-of-result"})
    out.push_back(std::string(kExact) + n);
  for (std::string_view n : arbiter_names())
    out.push_back(std::string(n));
  return out;
}

Method method_by_name(std::string_view name, const std::string& field) {
  if (!is_builtin(name))
    throw InputError(field, "unknown method '" + std::string(name) + "' (" + known_names() + ")");
  Method m;
  m.name = std::string(name);
  std::string_view preset_name = name;
  if (name.starts_with(kExact)) {
    preset_name.remove_prefix(kExact.size());
    m.restriction = RestrictionForm::exact;
  }
  // A baseline decides on the interval proposals of median-after, without a vote.
  const std::vector<std::string_view> baselines = arbiter_names();
  const bool baseline =
      std::find(baselines.begin(), baselines.end(), preset_name) != baselines.end();
  m.options = preset(baseline ? "median-after" : preset_name, field);
  if (baseline) m.options.baseline = std::string(preset_name);
  if (preset_name == "no-indiff-2") m.avoid = AvoidProposals::bounds;
  return m;
}

bool available(const Method& m) {
  return m.restriction == RestrictionForm::box || exact_restriction_available();
}

void require_available(const Method& m) {
  if (!available(m))
    throw InputError("method", "'" + m.name +
                                   "' uses the exact restriction, which needs intervote::nlopt; "
                                   "this build has none (configure with NLopt and muparser)");
}

Method read_method(const json& j, const std::string& field, const ScenarioReader& reader) {
  if (j.is_string()) return method_by_name(j.get<std::string>(), field);
  json_in::expect_object(
      j, field,
      {"name", "preset", "restriction", "avoid", "alternatives", "indifference", "before", "split",
       "fallback", "baseline", "agenda_cap", "preference", "vote", "select"});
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

std::vector<Method> read_methods(const json& j, const std::string& field,
                                 const ScenarioReader& reader) {
  json_in::expect_array(j, field);
  std::vector<Method> out;
  std::set<std::string, std::less<>> names;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string f = element(field, i);
    Method m = read_method(j[i], f, reader);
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

nlohmann::ordered_json to_json(const Method& m) {
  const Options& o = m.options;
  nlohmann::ordered_json j;
  j["name"] = m.name;
  j["restriction"] = to_string(m.restriction);
  j["avoid"] = to_string(m.avoid);
  j["alternatives"] = to_string(o.alternatives);
  j["indifference"] = to_string(o.indifference);
  j["before"] = to_string(o.before);
  j["split"] = to_string(o.split);
  j["fallback"] = o.fallback;
  j["baseline"] = o.baseline;
  j["agenda_cap"] = o.agenda_cap;
  j["preference"] = {{"measure", to_string(o.preference.measure)},
                     {"combine", to_string(o.preference.combine)},
                     {"scale", to_string(o.preference.scale)}};
  j["vote"] = {{"rule", o.vote.rule},
               {"ties", to_string(o.vote.ties)},
               {"tiebreak", to_string(o.vote.tiebreak)},
               {"approval", o.vote.approval},
               {"clones", to_string(o.vote.clones)}};
  j["select"] = {
      {"method", o.select.method}, {"sigma", o.select.sigma}, {"budget", o.select.budget}};
  return j;
}

std::string_view to_string(RestrictionForm f) {
  return f == RestrictionForm::box ? "box" : "exact";
}

std::string_view to_string(AvoidProposals a) {
  return a == AvoidProposals::one ? "one" : "bounds";
}

RestrictionForm parse_restriction_form(std::string_view s, const std::string& field) {
  if (s == "box") return RestrictionForm::box;
  if (s == "exact") return RestrictionForm::exact;
  throw InputError(field, "unknown restriction form '" + std::string(s) + "' (box, exact)");
}

AvoidProposals parse_avoid_proposals(std::string_view s, const std::string& field) {
  if (s == "one") return AvoidProposals::one;
  if (s == "bounds") return AvoidProposals::bounds;
  throw InputError(field, "unknown AvoidObstacle proposal '" + std::string(s) + "' (one, bounds)");
}

}  // namespace intervote::sim
