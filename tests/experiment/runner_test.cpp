#include <gtest/gtest.h>

#include <atomic>
#include <optional>
#include <sstream>

#include "intervote/error.hpp"
#include "intervote/experiment/runner.hpp"
#include "intervote/experiment/summary.hpp"
#include "support.hpp"

using namespace intervote;
using namespace intervote::experiment;
using intervote::experiment::test::fake_result;
using intervote::experiment::test::slow_episode;
using intervote::experiment::test::TempDir;

namespace {

const nlohmann::json kParameters = {{"config", "fake"}};
const std::vector<std::string> kMethods{"no-indiff-1", "median-before", "one-of-result"};
const std::vector<double> kRates{5, 15, 25};

RunnerOptions quiet(std::size_t jobs, bool trace = false) {
  RunnerOptions o;
  o.jobs = jobs;
  o.trace = trace;
  o.progress_style = ProgressStyle::none;
  return o;
}

void expect_same_rows(const std::vector<sim::RunResult>& a, const std::vector<sim::RunResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(same_result(a[i], b[i])) << a[i].method << ' ' << a[i].rate << ' ' << a[i].run;
}

}  // namespace

TEST(experiment_runner, SameRowsForAnyJobCount) {
  TempDir dir;
  const auto plan = make_plan(kMethods, kRates, 8, 42);
  std::vector<std::vector<sim::RunResult>> rows;
  std::vector<Trace> traces;
  for (std::size_t jobs : {1u, 2u, 5u}) {
    Store store(dir.file("jobs" + std::to_string(jobs) + ".sqlite"));
    const std::int64_t id = store.open_experiment(kParameters, 42);
    const RunReport report = run_experiment(
        store, id, plan, slow_episode(std::chrono::milliseconds(1)), quiet(jobs, true));
    EXPECT_EQ(report.planned, plan.size());
    EXPECT_EQ(report.computed, plan.size());
    EXPECT_EQ(report.already_stored, 0u);
    rows.push_back(store.runs(id));
    traces.push_back(store.trace(id, {"median-before", 15, 7}));
  }
  ASSERT_EQ(rows[0].size(), plan.size());
  expect_same_rows(rows[0], rows[1]);
  expect_same_rows(rows[0], rows[2]);
  EXPECT_FALSE(traces[0].empty());
  EXPECT_EQ(traces[0], traces[1]);
  EXPECT_EQ(traces[0], traces[2]);
}

TEST(experiment_runner, ResumesAfterAnEpisodeFailure) {
  TempDir dir;
  const auto plan = make_plan(kMethods, kRates, 5, 3);
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 3);

  std::atomic<int> calls{0};
  const Episode failing = [&](const Task& task, Trace* trace) {
    if (calls++ == 20) throw std::runtime_error("the simulator gave up");
    return fake_result(task, trace);
  };
  try {
    run_experiment(store, id, plan, failing, quiet(2));
    FAIL() << "no EpisodeError";
  } catch (const EpisodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the simulator gave up"), std::string::npos) << what;
    EXPECT_NE(what.find("method " + e.task().method), std::string::npos) << what;
    EXPECT_TRUE(e.cause());
  }
  const std::size_t stored = store.run_count(id);
  EXPECT_GE(stored, 19u);  // every run finished before the failure (up to one in flight)
  EXPECT_LT(stored, plan.size());

  std::atomic<std::size_t> resumed_calls{0};
  const Episode counting = [&](const Task& task, Trace* trace) {
    ++resumed_calls;
    return fake_result(task, trace);
  };
  const RunReport report = run_experiment(store, id, plan, counting, quiet(2));
  EXPECT_EQ(report.already_stored, stored);
  EXPECT_EQ(report.computed, plan.size() - stored);
  EXPECT_EQ(resumed_calls.load(), plan.size() - stored);  // nothing computed twice
  EXPECT_EQ(store.run_count(id), plan.size());

  // Run again: nothing left to do.
  const RunReport done = run_experiment(store, id, plan, counting, quiet(2));
  EXPECT_EQ(done.computed, 0u);
  EXPECT_EQ(done.already_stored, plan.size());
  EXPECT_EQ(store.run_count(id), plan.size());

  // And the rows are those of an uninterrupted experiment.
  Store fresh(dir.file("fresh.sqlite"));
  const std::int64_t fid = fresh.open_experiment(kParameters, 3);
  run_experiment(fresh, fid, plan, counting, quiet(1));
  expect_same_rows(store.runs(id), fresh.runs(fid));
}

TEST(experiment_runner, ANonStandardExceptionIsReported) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 3);
  const Episode throwing = [](const Task&, Trace*) -> sim::RunResult { throw 42; };
  EXPECT_THROW(run_experiment(store, id, make_plan({"a"}, {5}, 3, 3), throwing, quiet(1)),
               EpisodeError);
}

TEST(experiment_runner, RejectsAResultOfAnotherRun) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 3);
  const Episode wrong = [](const Task& task, Trace* trace) {
    sim::RunResult r = fake_result(task, trace);
    r.seed += 1;
    return r;
  };
  EXPECT_THROW(run_experiment(store, id, make_plan({"a"}, {5}, 3, 3), wrong, quiet(2)), Error);
  EXPECT_EQ(store.run_count(id), 0u);
  EXPECT_THROW(run_experiment(store, id, make_plan({"a"}, {5}, 3, 3), wrong, quiet(0)), InputError);
}

TEST(experiment_runner, ProgressIsOneLinePerTenthOffATerminal) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 3);
  std::ostringstream err;
  RunnerOptions options;
  options.jobs = 2;
  options.progress = &err;  // not std::cerr: lines, whatever standard error is
  run_experiment(store, id, make_plan(kMethods, kRates, 4, 3), fake_result, options);
  const std::string text = err.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 10) << text;
  EXPECT_NE(text.find("experiment: 11% (4/36 runs)"), std::string::npos) << text;
  EXPECT_NE(text.find("experiment: 100% (36/36 runs)"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA"), std::string::npos);

  std::ostringstream resumed;
  options.progress = &resumed;
  run_experiment(store, id, make_plan(kMethods, kRates, 5, 3), fake_result, options);
  EXPECT_NE(resumed.str().find("resuming: 36 of 45 runs already stored"), std::string::npos)
      << resumed.str();
}

TEST(experiment_runner, ProgressBarRedrawsOneLine) {
  std::ostringstream out;
  Progress bar(out, 4, ProgressStyle::bar, "exp");
  for (int i = 0; i < 4; ++i)
    bar.advance();
  bar.finish();
  bar.finish();
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("\rexp [.............................."), std::string::npos) << text;
  EXPECT_NE(text.find("[##############################] 4/4 in 0:00"), std::string::npos) << text;
  EXPECT_EQ(format_duration(65), "1:05");
  EXPECT_EQ(format_duration(7387), "2:03:07");
}

TEST(experiment_summary, TableByMethodAndRate) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 3);
  const auto result = [](std::string method, double rate, std::size_t run, bool success,
                         std::size_t steps, std::size_t locked, double us,
                         std::optional<double> smoothness, std::optional<double> clearance) {
    sim::RunResult r;
    r.method = std::move(method);
    r.rate = rate;
    r.run = run;
    r.success = success;
    r.steps = steps;
    r.locked_blocked = locked;
    r.decision_us_mean = 1000 + us;  // wall time: not what the summary reports
    r.decision_cpu_us_median = us;
    r.smoothness = smoothness;
    r.clearance_min = clearance;
    return r;
  };
  store.write_run(id, result("b", 5, 0, true, 30, 3, 10, 10, 0.5));
  store.write_run(id, result("b", 5, 1, false, 200, 100, 20, std::nullopt, 0.25));
  store.write_run(id, result("a", 5, 0, true, 40, 0, 1, 3, std::nullopt));
  store.write_run(id, result("b", 10, 0, false, 200, 0, 2, std::nullopt, std::nullopt));
  const auto rows = summarize(store, id, {"b"});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].method, "b");
  EXPECT_EQ(rows[0].rate, 5);
  EXPECT_EQ(rows[0].runs, 2u);
  EXPECT_DOUBLE_EQ(rows[0].success_pct, 50);
  EXPECT_DOUBLE_EQ(rows[0].mean_steps, 30);  // successful runs only
  EXPECT_DOUBLE_EQ(rows[0].locked_pct, (10.0 + 50.0) / 2);
  EXPECT_DOUBLE_EQ(rows[0].decision_cpu_us, 15);
  EXPECT_DOUBLE_EQ(rows[0].smoothness, 10);  // the runs that have one
  EXPECT_DOUBLE_EQ(rows[0].clearance, 0.375);
  EXPECT_EQ(rows[1].method, "b");
  EXPECT_EQ(rows[1].rate, 10);
  EXPECT_TRUE(std::isnan(rows[1].mean_steps));
  EXPECT_TRUE(std::isnan(rows[1].smoothness));
  EXPECT_TRUE(std::isnan(rows[1].clearance));
  EXPECT_EQ(rows[2].method, "a");
  EXPECT_EQ(
      format_summary(rows),
      "method   rate  runs  success%      steps   locked%  cpu_us_median smoothness clearance\n"
      "b           5     2      50.0       30.0     30.00           15.0       10.0     0.375\n"
      "b          10     1       0.0          -      0.00            2.0          -         -\n"
      "a           5     1     100.0       40.0      0.00            1.0        3.0         -\n");
}
