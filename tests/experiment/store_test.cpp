#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "intervote/error.hpp"
#include "intervote/experiment/merge.hpp"
#include "intervote/experiment/store.hpp"
#include "intervote/version.hpp"
#include "support.hpp"

using namespace intervote;
using namespace intervote::experiment;
using intervote::experiment::test::fake_result;
using intervote::experiment::test::TempDir;

namespace {

const nlohmann::json kParameters = {{"grid", 21}, {"obstacles", 0.25}, {"step_limit", 200}};

// Runs SQL on a file directly, bypassing Store, to make the files a Store must refuse.
void raw_sql(const std::filesystem::path& file, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

// The InputError message of opening file, or "" when it opens.
std::string open_error(const std::filesystem::path& file,
                       Store::Access access = Store::Access::read_write) {
  try {
    Store store(file, Store::Options{access});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(experiment_store, CreatesTheSchemaAndRecordsTheExperiment) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 2011);
  const ExperimentRecord e = store.experiment(id);
  EXPECT_EQ(e.parameters, kParameters.dump());
  EXPECT_EQ(e.seed, 2011u);
  EXPECT_EQ(e.version, kVersion);
  EXPECT_FALSE(e.host.empty());
  EXPECT_EQ(e.date.size(), 20u) << e.date;  // 2024-01-02T03:04:05Z
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(experiment_store, ReopeningFindsTheSameExperiment) {
  TempDir dir;
  std::int64_t id = 0;
  {
    Store store(dir.file("a.sqlite"));
    id = store.open_experiment(kParameters, 7);
    EXPECT_NE(store.open_experiment(kParameters, 8), id);
    EXPECT_NE(store.open_experiment({{"grid", 22}}, 7), id);
  }
  Store store(dir.file("a.sqlite"));
  // Key order in the JSON does not matter: parameters are stored canonically.
  const auto reordered = nlohmann::json::parse(R"({"step_limit":200,"obstacles":0.25,"grid":21})");
  EXPECT_EQ(store.open_experiment(reordered, 7), id);
  EXPECT_EQ(store.find_experiment(kParameters, 7), id);
  EXPECT_FALSE(store.find_experiment(kParameters, 9).has_value());
  EXPECT_EQ(store.experiments().size(), 3u);
}

// A sweep's world is named in its experiment's parameters; an experiment of one world is not.
TEST(experiment_store, WorldNameComesFromTheParameters) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t plain = store.open_experiment(kParameters, 7);
  nlohmann::json named = kParameters;
  named["world"] = "dense, wrapped";
  const std::int64_t world = store.open_experiment(named, 7);
  EXPECT_NE(world, plain);  // the name is part of the record
  EXPECT_EQ(world_name(store.experiment(plain)), "");
  EXPECT_EQ(world_name(store.experiment(world)), "dense, wrapped");
  EXPECT_EQ(world_name(ExperimentRecord{}), "");  // no parameters at all
}

TEST(experiment_store, WritesEachRunOnce) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 1);
  const Task task{"median-after", 10, 3, run_seed(1, "median-after", 10, 3)};
  const sim::RunResult r = fake_result(task, nullptr);
  EXPECT_EQ(store.write_run(id, r), WriteOutcome::written);
  sim::RunResult again = fake_result(task, nullptr);  // other decision times
  EXPECT_NE(again.decision_us_mean, r.decision_us_mean);
  EXPECT_EQ(store.write_run(id, again), WriteOutcome::already_stored);
  EXPECT_EQ(store.run_count(id), 1u);

  const auto runs = store.runs(id);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(same_result(runs[0], r));
  EXPECT_EQ(runs[0].decision_us_mean, r.decision_us_mean);  // the first write stays
  EXPECT_EQ(store.stored_runs(id), (std::set<RunKey>{{"median-after", 10, 3}}));

  sim::RunResult other = r;
  other.steps += 1;
  try {
    store.write_run(id, other);
    FAIL() << "a conflicting result was accepted";
  } catch (const ConflictError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("method median-after, rate 10, run 3"), std::string::npos) << what;
  }
  EXPECT_EQ(store.run_count(id), 1u);
}

TEST(experiment_store, KeepsNullApartFromZero) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 1);
  sim::RunResult r = fake_result({"a", 5, 0, 11}, nullptr);
  r.smoothness.reset();
  r.clearance_min = 0;
  store.write_run(id, r);
  r.run = 1;
  r.smoothness = 0;
  r.clearance_min.reset();
  store.write_run(id, r);
  const auto runs = store.runs(id);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_FALSE(runs[0].smoothness.has_value());
  EXPECT_EQ(runs[0].clearance_min, std::optional<double>(0));
  EXPECT_EQ(runs[1].smoothness, std::optional<double>(0));
  EXPECT_FALSE(runs[1].clearance_min.has_value());
  // Both are part of the result: a run that differs only there conflicts.
  r.smoothness = 0.5;
  EXPECT_FALSE(same_result(r, runs[1]));
  EXPECT_THROW(store.write_run(id, r), ConflictError);
}

TEST(experiment_store, KeepsFullSeedsAndTraces) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, ~0ULL);
  EXPECT_EQ(store.experiment(id).seed, ~0ULL);
  Task task{"one-of-result", 25, 0, ~0ULL - 1};
  Trace trace;
  const sim::RunResult r = fake_result(task, &trace);
  ASSERT_FALSE(trace.empty());
  store.write_run(id, r, &trace);
  EXPECT_EQ(store.runs(id).at(0).seed, ~0ULL - 1);
  EXPECT_EQ(store.trace(id, {"one-of-result", 25, 0}), trace);
  EXPECT_TRUE(store.has_traces());
  EXPECT_TRUE(store.trace(id, {"one-of-result", 25, 1}).empty());
}

TEST(experiment_store, TransactionRollsBack) {
  TempDir dir;
  Store store(dir.file("a.sqlite"));
  const std::int64_t id = store.open_experiment(kParameters, 1);
  EXPECT_THROW(store.transaction([&] {
    store.write_run(id, fake_result({"a", 5, 0, 11}, nullptr));
    throw Error("stop");
  }),
               Error);
  EXPECT_EQ(store.run_count(id), 0u);
  store.write_run(id, fake_result({"a", 5, 0, 11}, nullptr));  // usable afterwards
  EXPECT_EQ(store.run_count(id), 1u);
}

TEST(experiment_store, RefusesFilesThatAreNotResults) {
  TempDir dir;
  const auto text = dir.file("text.sqlite");
  std::ofstream(text) << "method,rate,run\nmedian-after,10,3\n" << std::string(200, 'x') << '\n';
  EXPECT_NE(open_error(text).find("not an SQLite database"), std::string::npos) << open_error(text);
  EXPECT_NE(open_error(text, Store::Access::read_only).find("not an SQLite database"),
            std::string::npos);

  const auto other = dir.file("other.sqlite");
  raw_sql(other, "CREATE TABLE runs (x INTEGER)");
  EXPECT_NE(open_error(other).find("not intervote results"), std::string::npos)
      << open_error(other);

  const auto future = dir.file("future.sqlite");
  { Store store(future); }
  raw_sql(future, "PRAGMA user_version = 99");
  EXPECT_NE(open_error(future).find("schema version 99"), std::string::npos) << open_error(future);

  const auto missing = dir.file("missing.sqlite");
  EXPECT_NE(open_error(missing, Store::Access::read_only).find("no such results database"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(missing));

  const auto empty = dir.file("empty.sqlite");
  std::ofstream{empty}.close();  // an empty file
  EXPECT_NE(open_error(empty, Store::Access::read_only).find("empty database"), std::string::npos);
  EXPECT_EQ(open_error(empty), "");  // read-write: an empty file becomes a results database

  try {
    Store store(text);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), text.string());  // the message starts with the file
  }
}

TEST(experiment_store, RefusesTheOlderSchemaNamingBothVersions) {
  // A file of schema version 1 (before smoothness and clearance_min): opening it to resume, to
  // read or to merge it is an error naming both versions, and leaves it as it was.
  TempDir dir;
  const auto old = dir.file("v1.sqlite");
  { Store(old).open_experiment(kParameters, 1); }
  raw_sql(old, "PRAGMA user_version = 1");
  const std::string expected = "intervote results of schema version 1; this build reads version " +
                               std::to_string(kSchemaVersion);
  EXPECT_EQ(kSchemaVersion, 3);
  EXPECT_NE(open_error(old).find(expected), std::string::npos) << open_error(old);
  EXPECT_NE(open_error(old, Store::Access::read_only).find(expected), std::string::npos);
  try {
    merge({old}, dir.file("merged.sqlite"));
    FAIL() << "merged a file of the old schema";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), old.string());
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("merged.sqlite")));
  // Version 2 (before shared worlds): the message says why it is not converted.
  const auto v2 = dir.file("v2.sqlite");
  { Store(v2).open_experiment(kParameters, 1); }
  raw_sql(v2, "PRAGMA user_version = 2");
  EXPECT_NE(open_error(v2).find("did not share worlds across methods; run the experiment again"),
            std::string::npos)
      << open_error(v2);
}

TEST(experiment_store, ReadOnlyStoreCannotWrite) {
  TempDir dir;
  const auto file = dir.file("a.sqlite");
  { Store(file).open_experiment(kParameters, 1); }
  Store store(file, Store::Options{Store::Access::read_only});
  EXPECT_EQ(store.experiments().size(), 1u);
  EXPECT_THROW(store.open_experiment(kParameters, 2), Error);
}
