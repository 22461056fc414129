#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "intervote/error.hpp"
#include "intervote/experiment/csv_export.hpp"
#include "intervote/experiment/merge.hpp"
#include "intervote/experiment/runner.hpp"
#include "support.hpp"

using namespace intervote;
using namespace intervote::experiment;
using intervote::experiment::test::fake_result;
using intervote::experiment::test::TempDir;

namespace {

const nlohmann::json kParameters = {{"config", "fake"}};
const std::vector<std::string> kMethods{"no-indiff-1", "median-before", "one-of-result"};
const std::vector<double> kRates{5, 15, 25};

RunnerOptions quiet(bool trace = false) {
  RunnerOptions o;
  o.jobs = 2;
  o.trace = trace;
  o.progress_style = ProgressStyle::none;
  return o;
}

// Runs (a shard of) the fake experiment into file.
void run_into(const std::filesystem::path& file, Shard shard, bool trace = false,
              const nlohmann::json& parameters = kParameters) {
  Store store(file);
  const std::int64_t id = store.open_experiment(parameters, 9);
  run_experiment(store, id, make_plan(kMethods, kRates, 6, 9, shard), fake_result, quiet(trace));
}

std::string runs_csv(const std::filesystem::path& file) {
  std::ostringstream out;
  write_runs_csv(Store(file, Store::Options{Store::Access::read_only}), out);
  return out.str();
}

// The CSV without the decision-time columns (wall-clock), found by the header's names.
std::string without_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> timing;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
      cells.push_back(cell);
    if (timing.empty())
      for (const std::string& name : cells)
        timing.push_back(name.rfind("decision_", 0) == 0);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i >= timing.size() || !timing[i]) out += cells[i] + ',';
    out += '\n';
  }
  return out;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(experiment_merge, ShardsMergeIntoTheUnshardedExperiment) {
  TempDir dir;
  run_into(dir.file("all.sqlite"), {}, true);
  std::vector<std::filesystem::path> shards;
  for (std::size_t k = 1; k <= 3; ++k) {
    shards.push_back(dir.file("shard" + std::to_string(k) + ".sqlite"));
    run_into(shards.back(), {k, 3}, true);
  }
  const MergeReport report = merge(shards, dir.file("merged.sqlite"));
  EXPECT_EQ(report.experiments, 1u);
  EXPECT_EQ(report.runs_written, kMethods.size() * kRates.size() * 6);
  EXPECT_EQ(report.runs_duplicate, 0u);
  EXPECT_EQ(without_times(runs_csv(dir.file("merged.sqlite"))),
            without_times(runs_csv(dir.file("all.sqlite"))));

  Store merged(dir.file("merged.sqlite"));
  Store all(dir.file("all.sqlite"));
  EXPECT_EQ(merged.experiments()[0].parameters, all.experiments()[0].parameters);
  EXPECT_EQ(merged.experiments()[0].date, Store(shards[0]).experiments()[0].date);
  EXPECT_EQ(merged.trace(1, {"median-before", 15, 4}), all.trace(1, {"median-before", 15, 4}));
  EXPECT_EQ(merged.integrity_check(), "ok");

  // Merging again, or overlapping inputs, adds nothing.
  const MergeReport again = merge({shards[0], dir.file("all.sqlite")}, dir.file("merged.sqlite"));
  EXPECT_EQ(again.runs_written, 0u);
  EXPECT_EQ(again.runs_duplicate, 18u + 54u);  // shard 1, then every run
  EXPECT_EQ(merged.run_count(1), report.runs_written);
}

TEST(experiment_merge, KeepsDistinctExperimentsApart) {
  TempDir dir;
  run_into(dir.file("a.sqlite"), {});
  run_into(dir.file("b.sqlite"), {}, false, {{"config", "other"}});
  const MergeReport report =
      merge({dir.file("a.sqlite"), dir.file("b.sqlite")}, dir.file("m.sqlite"));
  EXPECT_EQ(report.experiments, 2u);
  EXPECT_EQ(report.runs_written, 2 * kMethods.size() * kRates.size() * 6);
}

TEST(experiment_merge, ConflictingRunsAreAnErrorNamingThem) {
  TempDir dir;
  run_into(dir.file("good.sqlite"), {});
  {
    Store bad(dir.file("bad.sqlite"));
    const std::int64_t id = bad.open_experiment(kParameters, 9);
    sim::RunResult r =
        fake_result({"median-before", 15, 4, run_seed(9, "median-before", 15, 4)}, nullptr);
    r.steps += 1;
    r.success = !r.success;
    bad.write_run(id, r);
  }
  const auto out = dir.file("out.sqlite");
  try {
    merge({dir.file("good.sqlite"), dir.file("bad.sqlite")}, out);
    FAIL() << "no conflict reported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.field(), dir.file("bad.sqlite").string());
    EXPECT_NE(what.find("method median-before, rate 15, run 4"), std::string::npos) << what;
  }
  // All or nothing: the output holds no part of the failed merge.
  Store result(out);
  EXPECT_TRUE(result.experiments().empty());
}

TEST(experiment_merge, RefusesBadInputs) {
  TempDir dir;
  run_into(dir.file("a.sqlite"), {});
  std::ofstream(dir.file("junk.sqlite")) << std::string(1000, 'j');
  EXPECT_THROW(merge({dir.file("a.sqlite"), dir.file("junk.sqlite")}, dir.file("o.sqlite")),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.sqlite")));  // checked before the output
  EXPECT_THROW(merge({dir.file("a.sqlite"), dir.file("missing.sqlite")}, dir.file("o.sqlite")),
               InputError);
  EXPECT_THROW(merge({dir.file("a.sqlite")}, dir.file("a.sqlite")), InputError);
  EXPECT_THROW(merge({}, dir.file("o.sqlite")), InputError);
}

TEST(experiment_export, RunsCsvIsTidy) {
  TempDir dir;
  const auto file = dir.file("a.sqlite");
  {
    Store store(file);
    const std::int64_t id =
        store.open_experiment({{"note", "a, \"quoted\" value"}, {"world", "edge, wrapped"}}, 5);
    sim::RunResult r;
    r.method = "odd,name";
    r.rate = 12.5;
    r.run = 3;
    r.seed = 18446744073709551615ULL;
    r.world_seed = 42;
    r.success = true;
    r.steps = 34;
    r.locked_no_action = 2;
    r.locked_blocked = 1;
    r.decision_us_mean = 120.25;
    r.decision_us_median = 100;
    r.decision_us_max = 1e6;
    r.decision_cpu_us_mean = 110.5;
    r.decision_cpu_us_median = 90;
    r.decision_cpu_us_max = 2e5;
    r.agenda_mean = 0.1;
    r.agenda_max = 9;
    r.smoothness = 12.5;
    r.clearance_min = 0;  // 0 is a value, not NULL
    Trace trace{{0, 1.5, 2, 1, std::nullopt, LockCause::none, 3, 2.75, 4},
                {1, 1.5, 2, std::nullopt, std::nullopt, LockCause::no_action, 2.5, 2, 0}};
    store.write_run(id, r, &trace);
    r.method = "b";
    r.success = false;
    r.smoothness.reset();
    r.clearance_min.reset();
    store.write_run(id, r);
  }
  const auto files = export_csv(file, dir.file("csv"));
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(
      read(dir.file("csv") / "runs.csv"),
      "experiment,experiment_seed,world,method,rate,run,seed,world_seed,success,steps,"
      "locked_no_action,locked_blocked,decision_us_mean,decision_us_median,decision_us_max,"
      "decision_cpu_us_mean,decision_cpu_us_median,decision_cpu_us_max,agenda_mean,agenda_max,"
      "smoothness,clearance_min\n"
      "1,5,\"edge, wrapped\",b,12.5,3,18446744073709551615,42,0,34,2,1,120.25,100,1e+06,110.5,90,"
      "2e+05,0.1,9,,\n"
      "1,5,\"edge, wrapped\",\"odd,name\",12.5,3,18446744073709551615,42,1,34,2,1,120.25,100,"
      "1e+06,110.5,90,2e+05,0.1,9,12.5,0\n");
  const std::string experiments = read(dir.file("csv") / "experiments.csv");
  EXPECT_EQ(experiments.rfind(
                "experiment,seed,world,version,host,date,parameters\n1,5,\"edge, wrapped\",", 0),
            0u)
      << experiments;
  EXPECT_NE(experiments.find(",\"{\"\"note\"\":\"\"a, \\\"\"quoted\\\"\" value\"\",\"\"world\"\":"
                             "\"\"edge, wrapped\"\"}\"\n"),
            std::string::npos)
      << experiments;
  EXPECT_EQ(read(dir.file("csv") / "steps.csv"),
            "experiment,method,rate,run,step,x,y,speed,heading,lock,decision_us,decision_cpu_us,"
            "agenda\n"
            "1,\"odd,name\",12.5,3,0,1.5,2,1,,,3,2.75,4\n"
            "1,\"odd,name\",12.5,3,1,1.5,2,,,no-action,2.5,2,0\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("csv") / "runs.csv.partial"));
}

TEST(experiment_export, NoStepsFileWithoutATraceAndClearErrors) {
  TempDir dir;
  run_into(dir.file("a.sqlite"), {});
  const auto files = export_csv(dir.file("a.sqlite"), dir.file("out"));
  EXPECT_EQ(files.size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out") / "steps.csv"));
  const std::string csv = read(dir.file("out") / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 54);
  EXPECT_THROW(export_csv(dir.file("missing.sqlite"), dir.file("out2")), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing.sqlite")));
}
