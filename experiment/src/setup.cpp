#include "intervote/experiment/setup.hpp"

#include <cmath>
#include <sstream>

#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"

namespace intervote::experiment {

namespace {

// A whole number in [lo, hi] from the configuration.
std::uint64_t whole(const nlohmann::json& j, const std::string& field, double lo, double hi) {
  const double v = json_in::number(j, field);
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    throw InputError(field, "must be a whole number in [" +
                                std::to_string(static_cast<long long>(lo)) + ", " +
                                std::to_string(static_cast<long long>(hi)) + "]");
  return static_cast<std::uint64_t>(v);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');)
    out.push_back(item);
  return out;
}

std::vector<double> parse_rates(const std::string& text) {
  std::vector<double> out;
  for (const std::string& r : split_list(text)) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(r, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != r.size()) throw InputError("rates", "'" + r + "' is not a number");
    out.push_back(v);
  }
  return out;
}

// (Through text: the store compares parameters in nlohmann::json's canonical key order.)
nlohmann::json plain(const nlohmann::ordered_json& j) {
  return nlohmann::json::parse(j.dump());
}

sim::SimConfig read_world(const nlohmann::json& j, const std::string& field) {
  const sim::SimConfig world = sim::read_sim_config(j, field);
  sim::validate(world, field);
  return world;
}

// "worlds": [{"name": N, "sim": {...}}, ...], each world's "sim" keys replacing those of the
// top-level "sim" (the sweep's common part). Without "worlds", the one world of "sim".
// Their parameters get the methods later.
std::vector<World> read_worlds(const nlohmann::json& cfg) {
  const nlohmann::json base = cfg.contains("sim") ? cfg["sim"] : nlohmann::json::object();
  const sim::SimConfig base_world = read_world(base, "sim");  // its errors name "sim"
  std::vector<World> out;
  if (!cfg.contains("worlds")) {
    // No "world" key: the parameters of an experiment from before sweeps, so it resumes.
    out.push_back({"", base_world, {{"sim", plain(sim::to_json(base_world))}}});
    return out;
  }
  const nlohmann::json& worlds = cfg["worlds"];
  json_in::expect_array(worlds, "worlds");
  if (worlds.empty())
    throw InputError("worlds", "no world given (leave the key out for one world)");
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    const std::string field = element("worlds", k);
    const nlohmann::json& w = worlds[k];
    json_in::expect_object(w, field, {"name", "sim"});
    if (!w.contains("name"))
      throw InputError(member(field, "name"), "missing: each world of a sweep has a name");
    const std::string name = json_in::string(w["name"], member(field, "name"));
    if (name.empty()) throw InputError(member(field, "name"), "must not be empty");
    nlohmann::json merged = base;
    if (w.contains("sim")) {
      if (!w["sim"].is_object())
        throw InputError(member(field, "sim"), "expected an object of simulator keys");
      for (const auto& [key, value] : w["sim"].items())
        merged[key] = value;
    }
    const sim::SimConfig config = read_world(merged, member(field, "sim"));
    nlohmann::json resolved = plain(sim::to_json(config));
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].name == name)
        throw InputError(member(field, "name"),
                         "\"" + name + "\" names " + element("worlds", i) + " already");
      // The same world twice would run the same runs twice under two names.
      if (out[i].parameters["sim"] == resolved)
        throw InputError(
            field, "the same world as " + element("worlds", i) + " (\"" + out[i].name + "\")");
    }
    out.push_back({name, config, {{"world", name}, {"sim", std::move(resolved)}}});
  }
  return out;
}

}  // namespace

const sim::Method& ExperimentSetup::method(const std::string& name) const {
  for (const sim::Method& m : known)
    if (m.name == name) return m;
  std::string names;
  for (const sim::Method& m : known)
    names += (names.empty() ? "" : ", ") + m.name;
  throw InputError("methods", "unknown method '" + name + "' (known: " + names + ")");
}

ExperimentSetup read_setup(const ExperimentArgs& a, const std::optional<std::string>& config) {
  nlohmann::json cfg = nlohmann::json::object();
  if (config) cfg = json_in::parse(*config, "config");
  json_in::expect_object(cfg, "config", {"sim", "worlds", "methods", "runs", "rates", "seed"});

  ExperimentSetup s;
  s.worlds = read_worlds(cfg);
  // Every method this experiment knows: the built-ins, then the configuration's own.
  for (const std::string& n : sim::builtin_method_names())
    s.known.push_back(sim::method_by_name(n));
  s.chosen = sim::paper_method_names();
  if (cfg.contains("methods")) {
    s.chosen.clear();
    for (const sim::Method& m :
         sim::read_methods(cfg["methods"], "methods", ScenarioReader(builtin_registry()))) {
      s.chosen.push_back(m.name);
      bool builtin = false;
      for (const sim::Method& k : s.known)
        builtin = builtin || k.name == m.name;
      if (!builtin) s.known.push_back(m);
    }
  }
  if (!a.methods.empty()) s.chosen = split_list(a.methods);
  for (const std::string& n : s.chosen)
    sim::require_available(s.method(n));

  s.rates = {5, 10, 15, 20, 25};
  if (cfg.contains("rates")) {
    s.rates.clear();
    const nlohmann::json& rs = cfg["rates"];
    json_in::expect_array(rs, "rates");
    for (std::size_t k = 0; k < rs.size(); ++k)
      s.rates.push_back(json_in::number(rs[k], json_in::element("rates", k)));
  }
  if (!a.rates.empty()) s.rates = parse_rates(a.rates);
  s.runs = a.runs;
  if (cfg.contains("runs") && !a.runs_given) s.runs = whole(cfg["runs"], "runs", 1, kMaxRuns);
  s.seed = a.seed;
  if (cfg.contains("seed") && !a.seed_given)
    s.seed = whole(cfg["seed"], "seed", 0, 9007199254740992.0);

  // What determines a run's result: the world and every method's definition (so a subset of
  // the methods, another shard or job count resumes the same experiment).
  nlohmann::json methods = nlohmann::json::array();
  for (const sim::Method& m : s.known)
    methods.push_back(plain(sim::to_json(m)));
  for (World& w : s.worlds)
    w.parameters["methods"] = methods;
  return s;
}

std::vector<std::vector<experiment::Task>> make_plans(const ExperimentSetup& setup,
                                                      experiment::Shard shard) {
  std::vector<std::vector<experiment::Task>> plans;
  for (std::size_t w = 0; w < setup.worlds.size(); ++w)
    plans.push_back(
        experiment::make_plan(setup.chosen, setup.rates, setup.runs, setup.seed, shard));
  return plans;
}

}  // namespace intervote::experiment
