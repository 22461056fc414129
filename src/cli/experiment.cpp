// intervote experiment | merge | export: the paper's experiment (src/sim) run into SQLite
// (src/experiment), shards merged, runs exported as CSV.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "input.hpp"
#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/experiment/csv_export.hpp"
#include "intervote/experiment/merge.hpp"
#include "intervote/experiment/plan.hpp"
#include "intervote/experiment/runner.hpp"
#include "intervote/experiment/store.hpp"
#include "intervote/experiment/summary.hpp"
#include "intervote/experiment/trace.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/method.hpp"
#include "options.hpp"

namespace intervote::cli {

namespace {

struct ExperimentArgs {
  std::string config;
  std::string db;
  std::size_t runs = 200;
  std::string methods;
  std::string rates;
  std::uint64_t seed = 1;
  std::size_t jobs = 1;
  std::string shard;
  bool trace = false;
  bool runs_given = false, seed_given = false;  // on the command line (it wins over the config)
};

// Most runs per method and rate, on the command line as in the configuration.
constexpr std::uint64_t kMaxRuns = 1'000'000'000;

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

int run(const ExperimentArgs& a) {
  // The configuration: {"sim": {...}, "methods": [...], "runs": N, "rates": [...], "seed": S};
  // every key optional, the command line wins.
  nlohmann::json cfg = nlohmann::json::object();
  if (!a.config.empty()) cfg = json_in::parse(read_input(a.config), "config");
  json_in::expect_object(cfg, "config", {"sim", "methods", "runs", "rates", "seed"});
  const sim::SimConfig world =
      cfg.contains("sim") ? sim::read_sim_config(cfg["sim"], "sim") : sim::SimConfig{};
  sim::validate(world, "sim");

  // Every method this experiment knows: the built-ins, then the configuration's own.
  std::vector<sim::Method> known;
  for (const std::string& n : sim::builtin_method_names())
    known.push_back(sim::method_by_name(n));
  std::vector<std::string> chosen = sim::paper_method_names();
  if (cfg.contains("methods")) {
    chosen.clear();
    for (const sim::Method& m :
         sim::read_methods(cfg["methods"], "methods", ScenarioReader(builtin_registry()))) {
      chosen.push_back(m.name);
      bool builtin = false;
      for (const sim::Method& k : known)
        builtin = builtin || k.name == m.name;
      if (!builtin) known.push_back(m);
    }
  }
  if (!a.methods.empty()) chosen = split_list(a.methods);
  auto find = [&](const std::string& name) -> const sim::Method& {
    for (const sim::Method& m : known)
      if (m.name == name) return m;
    std::string names;
    for (const sim::Method& m : known)
      names += (names.empty() ? "" : ", ") + m.name;
    throw InputError("methods", "unknown method '" + name + "' (known: " + names + ")");
  };
  for (const std::string& n : chosen)
    sim::require_available(find(n));

  std::vector<double> rates{5, 10, 15, 20, 25};
  if (cfg.contains("rates")) {
    rates.clear();
    const nlohmann::json& rs = cfg["rates"];
    json_in::expect_array(rs, "rates");
    for (std::size_t k = 0; k < rs.size(); ++k)
      rates.push_back(json_in::number(rs[k], json_in::element("rates", k)));
  }
  if (!a.rates.empty()) rates = parse_rates(a.rates);
  std::size_t runs = a.runs;
  if (cfg.contains("runs") && !a.runs_given) runs = whole(cfg["runs"], "runs", 1, kMaxRuns);
  std::uint64_t seed = a.seed;
  if (cfg.contains("seed") && !a.seed_given)
    seed = whole(cfg["seed"], "seed", 0, 9007199254740992.0);

  // What determines a run's result: the world and every method's definition (so a subset of
  // the methods, another shard or job count resumes the same experiment).
  // (Through text: the store compares parameters in nlohmann::json's canonical key order.)
  auto plain = [](const nlohmann::ordered_json& j) { return nlohmann::json::parse(j.dump()); };
  nlohmann::json parameters = {{"sim", plain(sim::to_json(world))},
                               {"methods", nlohmann::json::array()}};
  for (const sim::Method& m : known)
    parameters["methods"].push_back(plain(sim::to_json(m)));

  experiment::Store store(a.db);
  const std::int64_t id = store.open_experiment(parameters, seed);
  const experiment::Shard shard =
      a.shard.empty() ? experiment::Shard{} : experiment::parse_shard(a.shard);
  const std::vector<experiment::Task> plan =
      experiment::make_plan(chosen, rates, runs, seed, shard);
  experiment::RunnerOptions options;
  options.jobs = a.jobs;
  options.trace = a.trace;
  const auto episode = [&](const experiment::Task& t, experiment::Trace* trace) {
    const sim::StepObserver observe = trace != nullptr ? experiment::trace_into(*trace) : nullptr;
    return sim::run_episode(world, find(t.method), t.rate, t.run, t.seed,
                            trace != nullptr ? &observe : nullptr);
  };
  const experiment::RunReport report =
      experiment::run_experiment(store, id, plan, episode, options);
  std::cerr << "intervote: " << count_of(report.computed, "run") << " computed, "
            << report.already_stored << " already stored, in " << report.seconds << " s; database "
            << a.db << '\n';
  std::cout << experiment::format_summary(experiment::summarize(store, id, chosen));
  return 0;
}

}  // namespace

Command add_experiment(CLI::App& app) {
  auto a = std::make_shared<ExperimentArgs>();
  CLI::App* sub = app.add_subcommand(
      "experiment",
      "Run the paper's experiment (an agent crossing a grid of moving obstacles) for methods x "
      "change rates x runs into a SQLite database, then print a summary. Stored runs are "
      "skipped: an interrupted experiment resumes where it stopped.");
  sub->add_option("CONFIG", a->config,
                  "JSON configuration {\"sim\": {...}, \"methods\": [...], \"rates\": [...], "
                  "\"runs\": N, \"seed\": S} (docs/simulator.md); default the paper's setup");
  sub->add_option("--db", a->db, "SQLite database to write (created if missing)")->required();
  CLI::Option* runs =
      sub->add_option("--runs", a->runs, "runs per method and rate, 1 to 1000000000 (default 200)")
          ->check(whole_number(1, kMaxRuns))
          ->type_name("N");
  std::string builtin;
  for (const std::string& n : sim::builtin_method_names())
    builtin += (builtin.empty() ? "" : ", ") + n;
  sub->add_option("--methods", a->methods,
                  "comma-separated method names: built-in (" + builtin +
                      ") or the configuration's; default the paper's six");
  sub->add_option("--rates", a->rates, "comma-separated change rates in % (default 5,10,15,20,25)");
  CLI::Option* seed =
      sub->add_option("--seed", a->seed, "experiment seed, a whole number >= 0 (default 1)")
          ->check(whole_number(0))
          ->type_name("S");
  sub->add_option("--jobs", a->jobs,
                  "worker threads, 1 or more (default 1; results do not depend on it)")
      ->check(whole_number(1))
      ->type_name("N");
  sub->add_option("--shard", a->shard,
                  "K/N: run only the K-th of N disjoint parts (merge them with `intervote merge`)");
  sub->add_flag("--trace", a->trace, "also store every step (the steps table)");
  return {sub, [a, runs, seed] {
            a->runs_given = runs->count() > 0;
            a->seed_given = seed->count() > 0;
            return run(*a);
          }};
}

Command add_merge(CLI::App& app) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto db = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "merge",
      "Merge experiment databases (e.g. shards) into one; identical runs are kept once, "
      "conflicting ones are an error");
  sub->add_option("INPUTS", *inputs, "databases to merge")->required();
  sub->add_option("--db", *db, "database to write")->required();
  return {sub, [inputs, db] {
            std::vector<std::filesystem::path> in(inputs->begin(), inputs->end());
            const experiment::MergeReport r = experiment::merge(in, *db);
            std::cerr << "intervote: " << count_of(r.runs_written, "run") << " written, "
                      << count_of(r.runs_duplicate, "duplicate") << ", "
                      << count_of(r.experiments, "experiment") << '\n';
            return 0;
          }};
}

Command add_export(CLI::App& app) {
  auto db = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("export", "Write an experiment database as tidy CSV files");
  sub->add_option("FILE", *db, "experiment database")->required();
  sub->add_option("--csv", *dir, "directory for the CSV files")->required();
  return {sub, [db, dir] {
            for (const auto& p : experiment::export_csv(*db, *dir))
              std::cout << p.string() << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
