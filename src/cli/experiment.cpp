// intervote experiment | merge | export: the paper's experiment (src/sim) run into SQLite
// (src/experiment), shards merged, runs exported as CSV.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "input.hpp"
#include "intervote/error.hpp"
#include "intervote/experiment/csv_export.hpp"
#include "intervote/experiment/merge.hpp"
#include "intervote/experiment/setup.hpp"
#include "intervote/experiment/store.hpp"
#include "intervote/experiment/sweep.hpp"
#include "intervote/sim/method.hpp"
#include "options.hpp"
#if INTERVOTE_WITH_MPI
#include "mpi_sweep.hpp"
#endif

namespace intervote::cli {

namespace {

int run(const experiment::ExperimentArgs& a) {
  if (a.mpi) {
#if INTERVOTE_WITH_MPI
    return run_mpi_sweep(a);
#else
    throw InputError("mpi",
                     "this intervote was built without MPI (configure with an MPI "
                     "installed, e.g. Debian's libopenmpi-dev, and -DINTERVOTE_WITH_MPI=ON)");
#endif
  }
  const experiment::ExperimentSetup setup =
      read_setup(a, a.config.empty() ? std::nullopt : std::optional(read_input(a.config)));
  const experiment::Shard shard =
      a.shard.empty() ? experiment::Shard{} : experiment::parse_shard(a.shard);
  const auto plans = make_plans(setup, shard);

  const auto start = std::chrono::steady_clock::now();
  experiment::Store store(a.db);
  experiment::RunnerOptions options;
  options.jobs = a.jobs;
  options.trace = a.trace;
  const experiment::SweepReport report = run_sweep(store, setup, plans, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "intervote: " << count_of(report.computed, "run") << " computed, "
            << report.already_stored << " already stored, in " << seconds << " s; database " << a.db
            << '\n';
  std::cout << sweep_summary(store, setup);
  return 0;
}

}  // namespace

Command add_experiment(CLI::App& app) {
  auto a = std::make_shared<experiment::ExperimentArgs>();
  CLI::App* sub = app.add_subcommand(
      "experiment",
      "Run the paper's experiment (an agent crossing a grid of moving obstacles) for worlds x "
      "methods x change rates x runs into a SQLite database, then print a summary. Stored runs "
      "are skipped: an interrupted experiment resumes where it stopped.");
  sub->add_option("CONFIG", a->config,
                  "JSON configuration {\"sim\": {...}, \"worlds\": [...], \"methods\": [...], "
                  "\"rates\": [...], \"runs\": N, \"seed\": S} (docs/sweeps.md); default the "
                  "paper's setup");
  sub->add_option("--db", a->db, "SQLite database to write (created if missing)")->required();
  CLI::Option* runs =
      sub->add_option("--runs", a->runs, "runs per method and rate, 1 to 1000000000 (default 200)")
          ->check(whole_number(1, experiment::kMaxRuns))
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
  sub->add_flag("--mpi", a->mpi,
                "spread the runs over the ranks of `mpirun -n N intervote experiment ... --mpi`; "
                "rank 0 merges them into the database (docs/sweeps.md)");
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
