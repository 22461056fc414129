// Crash safety and concurrency through real processes: a child experiment killed with SIGKILL
// mid-way, and two processes writing one database at once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "intervote/error.hpp"
#include "intervote/experiment/runner.hpp"
#include "support.hpp"

using namespace intervote;
using namespace intervote::experiment;
using intervote::experiment::test::fake_result;
using intervote::experiment::test::slow_episode;
using intervote::experiment::test::TempDir;

namespace {

const nlohmann::json kParameters = {{"config", "fake"}, {"steps", 200}};
const std::vector<std::string> kMethods{"no-indiff-1", "product", "median-after"};
const std::vector<double> kRates{5, 25};

RunnerOptions quiet(std::size_t jobs, bool trace) {
  RunnerOptions o;
  o.jobs = jobs;
  o.trace = trace;
  o.progress_style = ProgressStyle::none;
  return o;
}

// Forks a process that runs the experiment into file and exits 0, or 1 after printing its error.
pid_t spawn_experiment(const std::filesystem::path& file, const nlohmann::json& parameters,
                       const std::vector<Task>& plan, std::chrono::milliseconds delay,
                       std::size_t jobs, bool trace) {
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  int status = 0;
  try {
    Store store(file);
    const std::int64_t id = store.open_experiment(parameters, 1);
    run_experiment(store, id, plan, slow_episode(delay), quiet(jobs, trace));
  } catch (const std::exception& e) {
    std::cerr << "child: " << e.what() << '\n';
    status = 1;
  }
  std::cerr.flush();
  _exit(status);  // no gtest teardown in the child
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs stored so far, read through a connection of this process (0 while the file is new).
std::size_t stored_now(const std::filesystem::path& file) {
  try {
    if (!std::filesystem::exists(file)) return 0;
    Store store(file, Store::Options{Store::Access::read_only});
    const auto id = store.find_experiment(kParameters, 1);
    return id ? store.run_count(*id) : 0;
  } catch (const Error&) {  // the child is still creating the schema
    return 0;
  }
}

void expect_complete(Store& store, std::int64_t id, const std::vector<Task>& plan, bool traced) {
  EXPECT_EQ(store.integrity_check(), "ok");
  EXPECT_EQ(store.run_count(id), plan.size());  // UNIQUE makes a doubled run impossible; check
  std::set<RunKey> expected;
  for (const Task& t : plan)
    expected.insert({t.method, t.rate, t.run});
  EXPECT_EQ(store.stored_runs(id), expected);
  const auto runs = store.runs(id);
  for (const sim::RunResult& r : runs) {
    const Task task{r.method, r.rate, r.run, run_seed(1, r.method, r.rate, r.run),
                    world_seed(1, r.rate, r.run)};
    Trace trace;
    EXPECT_TRUE(same_result(r, fake_result(task, &trace))) << r.method << ' ' << r.run;
    if (traced) {
      EXPECT_EQ(store.trace(id, {r.method, r.rate, r.run}), trace);
    }
  }
}

}  // namespace

TEST(experiment_crash, KilledAndResumedEndsWithEveryRunOnce) {
  TempDir dir;
  const auto file = dir.file("killed.sqlite");
  const auto plan = make_plan(kMethods, kRates, 20, 1);  // 120 runs, about 1.5 s with 2 jobs
  const pid_t child =
      spawn_experiment(file, kParameters, plan, std::chrono::milliseconds(25), 2, true);
  ASSERT_GT(child, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (stored_now(file) < plan.size() / 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(kill(child, SIGKILL), 0);
  EXPECT_EQ(wait_exit_code(child), 128 + SIGKILL);

  const std::size_t survived = stored_now(file);
  EXPECT_GE(survived, plan.size() / 4);
  EXPECT_LT(survived, plan.size()) << "the child finished before the kill: nothing was tested";

  Store store(file);
  const std::int64_t id = store.open_experiment(kParameters, 1);
  EXPECT_EQ(store.experiments().size(), 1u);  // resumed, not a second experiment
  EXPECT_EQ(store.integrity_check(), "ok");
  const RunReport report = run_experiment(store, id, plan, fake_result, quiet(2, true));
  EXPECT_EQ(report.already_stored, survived);
  EXPECT_EQ(report.computed, plan.size() - survived);
  expect_complete(store, id, plan, true);
}

TEST(experiment_crash, TwoProcessesWritingTheSameExperiment) {
  TempDir dir;
  const auto file = dir.file("shared.sqlite");  // created by the two at once
  const auto plan = make_plan(kMethods, kRates, 10, 1);
  const pid_t a = spawn_experiment(file, kParameters, plan, std::chrono::milliseconds(2), 2, true);
  const pid_t b = spawn_experiment(file, kParameters, plan, std::chrono::milliseconds(2), 1, true);
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  EXPECT_EQ(wait_exit_code(a), 0);
  EXPECT_EQ(wait_exit_code(b), 0);

  Store store(file);
  ASSERT_EQ(store.experiments().size(), 1u);
  expect_complete(store, store.experiments()[0].id, plan, true);
}

TEST(experiment_crash, TwoProcessesWritingDifferentExperiments) {
  TempDir dir;
  const auto file = dir.file("shared.sqlite");
  const auto plan = make_plan(kMethods, kRates, 10, 1);
  const nlohmann::json other = {{"config", "other"}};
  const pid_t a = spawn_experiment(file, kParameters, plan, std::chrono::milliseconds(1), 2, false);
  const pid_t b = spawn_experiment(file, other, plan, std::chrono::milliseconds(1), 2, false);
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  EXPECT_EQ(wait_exit_code(a), 0);
  EXPECT_EQ(wait_exit_code(b), 0);

  Store store(file);
  ASSERT_EQ(store.experiments().size(), 2u);
  expect_complete(store, *store.find_experiment(kParameters, 1), plan, false);
  expect_complete(store, *store.find_experiment(other, 1), plan, false);
}

TEST(experiment_crash, ABusyDatabaseGivesAClearError) {
  TempDir dir;
  const auto file = dir.file("busy.sqlite");
  Store holder(file);
  const std::int64_t id = holder.open_experiment(kParameters, 1);
  Store::Options impatient;
  impatient.busy_timeout = std::chrono::milliseconds(50);
  Store second(file, impatient);
  holder.transaction([&] {  // holds the write lock past the other's timeout
    try {
      second.write_run(id, fake_result({"a", 5, 0, 1}, nullptr));
      ADD_FAILURE() << "wrote through another connection's write lock";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("locked by another connection"), std::string::npos)
          << e.what();
    }
  });
  EXPECT_EQ(second.write_run(id, fake_result({"a", 5, 0, 1}, nullptr)), WriteOutcome::written);
  EXPECT_EQ(holder.integrity_check(), "ok");
}
