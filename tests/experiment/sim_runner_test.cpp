// The runner and the store driving the real simulator (intervote::sim), not a fake episode:
// the same rows for any job count and for the union of the shards, and a resumed experiment that
// loses and duplicates nothing. (The fake-episode versions are in runner_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <stdexcept>

#include "intervote/experiment/merge.hpp"
#include "intervote/experiment/runner.hpp"
#include "intervote/experiment/trace.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/method.hpp"
#include "support.hpp"

using namespace intervote;
using namespace intervote::experiment;
using intervote::experiment::test::TempDir;

namespace {

// Small enough for a few seconds in all: every box method of Table 2, two rates, a few runs;
// plus one run of an exact method (certified paving, ~100x dearer) when this build has NLopt.
const std::vector<std::string> kBoxMethods = sim::paper_method_names();
const std::vector<double> kRates{5, 25};
constexpr std::size_t kRuns = 3;
constexpr std::uint64_t kSeed = 11;

// The paper's world with a shorter step limit (most runs still reach the target).
sim::SimConfig small_world() {
  sim::SimConfig c;
  c.step_limit = 50;
  return c;
}
const sim::SimConfig kWorld = small_world();

// The box methods' plan, then one exact run, split into shards as make_plan does (the task at
// position i belongs to shard (i mod N) + 1).
std::vector<Task> small_plan(Shard shard = {}) {
  std::vector<Task> all = make_plan(kBoxMethods, kRates, kRuns, kSeed);
  if (sim::available(sim::method_by_name("exact-one-of-result")))
    for (const Task& t : make_plan({"exact-one-of-result"}, {15}, 1, kSeed))
      all.push_back(t);
  std::vector<Task> plan;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i % shard.count + 1 == shard.index) plan.push_back(all[i]);
  return plan;
}

nlohmann::json parameters() {
  return {{"sim", nlohmann::json::parse(sim::to_json(kWorld).dump())}, {"test", "sim_runner"}};
}

sim::Method method(const std::string& name) {
  return sim::method_by_name(name);
}

// The real episode, as `intervote experiment` calls it; counts its calls.
Episode real_episode(std::atomic<std::size_t>* calls = nullptr) {
  return [calls](const Task& t, Trace* trace) {
    if (calls) ++*calls;
    const sim::StepObserver observe = trace ? experiment::trace_into(*trace) : nullptr;
    sim::RunResult r = sim::run_episode(kWorld, method(t.method), t.rate, t.run,
                                        {t.world_seed, t.seed}, trace ? &observe : nullptr);
    if (trace)
      for (StepRow& row : *trace)
        row.decision_us = row.decision_cpu_us = 0;  // times, compared nowhere
    return r;
  };
}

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
    EXPECT_TRUE(same_result(a[i], b[i]))
        << a[i].method << ' ' << a[i].rate << ' ' << a[i].run << " vs " << b[i].method << ' '
        << b[i].rate << ' ' << b[i].run;
}

// Runs the plan into a fresh file; returns its rows.
std::vector<sim::RunResult> run_into(const std::filesystem::path& file,
                                     const std::vector<Task>& plan, std::size_t jobs,
                                     bool trace = false) {
  Store store(file);
  const std::int64_t id = store.open_experiment(parameters(), kSeed);
  const RunReport report = run_experiment(store, id, plan, real_episode(), quiet(jobs, trace));
  EXPECT_EQ(report.computed, plan.size());
  EXPECT_EQ(store.run_count(id), plan.size());
  return store.runs(id);
}

}  // namespace

TEST(experiment_sim_runner, TheRowsAreAFunctionOfTheSeed) {
  // Sanity: the rows vary (a constant episode would pass every test below).
  TempDir dir;
  const auto rows = run_into(dir.file("a.sqlite"), small_plan(), 2);
  ASSERT_EQ(rows.size(), small_plan().size());
  std::size_t distinct_steps = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    distinct_steps += rows[i].steps != rows[0].steps;
  EXPECT_GT(distinct_steps, 0u);
  for (const sim::RunResult& r : rows) {
    EXPECT_GT(r.steps, 0u);
    EXPECT_LE(r.locked_no_action + r.locked_blocked, r.steps);
    EXPECT_GT(r.decision_us_mean, 0);
  }
}

TEST(experiment_sim_runner, SameRowsForOneAndTwoJobs) {
  TempDir dir;
  const auto plan = small_plan();
  const auto one = run_into(dir.file("jobs1.sqlite"), plan, 1, /*trace=*/true);
  const auto two = run_into(dir.file("jobs2.sqlite"), plan, 2, /*trace=*/true);
  expect_same_rows(one, two);
  // The traces too, step by step (decision_us is 0 in both: see real_episode).
  Store a(dir.file("jobs1.sqlite"), {Store::Access::read_only});
  Store b(dir.file("jobs2.sqlite"), {Store::Access::read_only});
  const std::int64_t ia = a.experiments().at(0).id, ib = b.experiments().at(0).id;
  for (const Task& t : plan) {
    const RunKey key{t.method, t.rate, t.run};
    const Trace ta = a.trace(ia, key);
    ASSERT_FALSE(ta.empty()) << t.method;
    EXPECT_EQ(ta, b.trace(ib, key)) << t.method << ' ' << t.rate << ' ' << t.run;
  }
}

TEST(experiment_sim_runner, TheUnionOfTheShardsIsTheWholeExperiment) {
  TempDir dir;
  const auto whole = run_into(dir.file("whole.sqlite"), small_plan(), 2);
  const auto s1 = small_plan({1, 2}), s2 = small_plan({2, 2});
  EXPECT_FALSE(s1.empty());
  EXPECT_FALSE(s2.empty());
  EXPECT_EQ(s1.size() + s2.size(), whole.size());
  run_into(dir.file("s1.sqlite"), s1, 1);
  run_into(dir.file("s2.sqlite"), s2, 2);
  const MergeReport report =
      merge({dir.file("s1.sqlite"), dir.file("s2.sqlite")}, dir.file("merged.sqlite"));
  EXPECT_EQ(report.runs_written, whole.size());
  EXPECT_EQ(report.runs_duplicate, 0u);
  Store merged(dir.file("merged.sqlite"), {Store::Access::read_only});
  ASSERT_EQ(merged.experiments().size(), 1u);
  expect_same_rows(whole, merged.runs(merged.experiments()[0].id));

  // Both shards written into one file by the runner (as two scheduler jobs sharing a disk would).
  Store shared(dir.file("shared.sqlite"));
  const std::int64_t id = shared.open_experiment(parameters(), kSeed);
  run_experiment(shared, id, s2, real_episode(), quiet(2));
  run_experiment(shared, id, s1, real_episode(), quiet(1));
  expect_same_rows(whole, shared.runs(id));
}

TEST(experiment_sim_runner, ResumingPartOfThePlanThenTheWholeLosesAndDuplicatesNothing) {
  TempDir dir;
  const auto plan = small_plan();
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(parameters(), kSeed);

  // First a part of the plan (as an experiment stopped after some methods) ...
  const std::vector<Task> part(plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(7));
  std::atomic<std::size_t> calls{0};
  EXPECT_EQ(run_experiment(store, id, part, real_episode(&calls), quiet(2)).computed, part.size());
  EXPECT_EQ(store.run_count(id), part.size());

  // ... then the whole: only what is missing is computed.
  calls = 0;
  const RunReport report = run_experiment(store, id, plan, real_episode(&calls), quiet(2));
  EXPECT_EQ(report.planned, plan.size());
  EXPECT_EQ(report.already_stored, part.size());
  EXPECT_EQ(report.computed, plan.size() - part.size());
  EXPECT_EQ(calls.load(), plan.size() - part.size());
  EXPECT_EQ(store.run_count(id), plan.size());

  // The rows are those of an uninterrupted experiment, each run once.
  const auto rows = store.runs(id);
  std::set<RunKey> keys;
  for (const sim::RunResult& r : rows)
    keys.insert({r.method, r.rate, r.run});
  EXPECT_EQ(keys.size(), plan.size());
  expect_same_rows(rows, run_into(dir.file("fresh.sqlite"), plan, 1));
}

TEST(experiment_sim_runner, ResumingAfterAnInterruptionLosesAndDuplicatesNothing) {
  TempDir dir;
  const auto plan = small_plan();
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(parameters(), kSeed);

  // The experiment is interrupted at its 12th episode (the runner stops, keeping what finished).
  std::atomic<std::size_t> calls{0};
  const Episode episode = real_episode();
  const Episode interrupted = [&](const Task& t, Trace* trace) {
    if (calls++ == 11) throw std::runtime_error("interrupted");
    return episode(t, trace);
  };
  EXPECT_THROW(run_experiment(store, id, plan, interrupted, quiet(2)), EpisodeError);
  const std::size_t stored = store.run_count(id);
  EXPECT_GE(stored, 10u);  // all that finished before (one may have been in flight)
  EXPECT_LT(stored, plan.size());

  std::atomic<std::size_t> resumed{0};
  const RunReport report = run_experiment(store, id, plan, real_episode(&resumed), quiet(2));
  EXPECT_EQ(report.already_stored, stored);
  EXPECT_EQ(report.computed, plan.size() - stored);
  EXPECT_EQ(resumed.load(), plan.size() - stored);
  EXPECT_EQ(store.run_count(id), plan.size());
  expect_same_rows(store.runs(id), run_into(dir.file("fresh.sqlite"), plan, 2));
}
