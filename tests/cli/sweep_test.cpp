// Sweeps through the binary: one invocation runs several world configurations ("worlds"), each
// its own experiment recorded with its world, summarised, sharded and merged, and exported with
// a world column; a world of a sweep gives the rows it gives alone. Bad worlds name the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bounded_run.hpp"

namespace {

namespace fs = std::filesystem;
using intervote::test::Bounded;

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "intervote_sweep_" + std::to_string(getpid()) + "_" + name;
}

Bounded run(const std::vector<std::string>& args, const std::string& input = "") {
  static int calls = 0;
  const std::string base = scratch(std::to_string(calls++)), in = base + ".in";
  std::ofstream(in) << input;
  Bounded r = intervote::test::run_bounded(INTERVOTE_BIN, args, in, base, {512, 60});
  std::remove(in.c_str());
  return r;
}

void remove_db(const std::string& db) {
  for (const char* suffix : {"", "-wal", "-shm"})
    std::remove((db + suffix).c_str());
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The CSV's lines as cells.
std::vector<std::vector<std::string>> table(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(slurp(csv));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');)
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    out.push_back(cells);
  }
  return out;
}

// runs.csv's rows of one world ("" for all), without the experiment's id, the world and the
// wall-clock decision times: what a run's result is.
std::vector<std::string> results(const std::string& csv, const std::string& world) {
  const auto t = table(csv);
  std::vector<std::string> out;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!world.empty() && t[i][2] != world) continue;
    std::string row;
    for (std::size_t c = 0; c < t[0].size(); ++c)
      if (t[0][c] != "experiment" && t[0][c] != "world" && t[0][c].rfind("decision_", 0) != 0)
        row += t[i][c] + ",";
    out.push_back(row);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const char* kSweep = R"({
  "sim": {"width": 12, "height": 12, "step_limit": 60},
  "worlds": [{"name": "invisible-edge"},
             {"name": "obstacle-edge", "sim": {"edge": "obstacle"}}],
  "methods": ["no-indiff-1", "median-after"], "rates": [5, 25], "runs": 2, "seed": 3})";

TEST(CliSweep, WorldsRunAsExperimentsOfTheirOwn) {
  const std::string db = scratch("sweep.sqlite"), alone = scratch("alone.sqlite"),
                    csv = scratch("csv"), csv_alone = scratch("csv_alone");
  remove_db(db);
  remove_db(alone);
  const Bounded r = run({"experiment", "-", "--db", db, "--jobs", "2"}, kSweep);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("16 runs computed, 0 already stored"), std::string::npos) << r.err;
  // A table per world, under its name.
  ASSERT_EQ(r.out.rfind("world invisible-edge\nmethod ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\n\nworld obstacle-edge\nmethod "), std::string::npos) << r.out;
  // Two names, two headers, 2 x 4 rows and the line between the tables.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2 + 2 + 2 * 4 + 1) << r.out;

  const Bounded again = run({"experiment", "-", "--db", db}, kSweep);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("0 runs computed, 16 already stored"), std::string::npos) << again.err;

  // Recorded: an experiment per world, its name and its whole configuration.
  ASSERT_EQ(run({"export", db, "--csv", csv}).status, 0);
  const auto experiments = table(csv + "/experiments.csv");
  ASSERT_EQ(experiments.size(), 3u);
  EXPECT_EQ(experiments[0][2], "world");
  EXPECT_EQ(experiments[1][2], "invisible-edge");
  EXPECT_EQ(experiments[2][2], "obstacle-edge");
  const std::string records = slurp(csv + "/experiments.csv");
  EXPECT_NE(records.find("\"\"edge\"\":\"\"obstacle\"\""), std::string::npos) << records;
  EXPECT_NE(records.find("\"\"width\"\":12"), std::string::npos) << records;
  ASSERT_EQ(results(csv + "/runs.csv", "").size(), 16u);

  // The second world alone (no "worlds"): the same runs, as its runs share the sweep's seeds.
  const Bounded one = run({"experiment", "-", "--db", alone}, R"({
    "sim": {"width": 12, "height": 12, "step_limit": 60, "edge": "obstacle"},
    "methods": ["no-indiff-1", "median-after"], "rates": [5, 25], "runs": 2, "seed": 3})");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(run({"export", alone, "--csv", csv_alone}).status, 0);
  // No world outside a sweep, and parameters without a "world" key: those of a database
  // written before sweeps, so it resumes.
  EXPECT_EQ(table(csv_alone + "/experiments.csv")[1][2], "");
  EXPECT_EQ(slurp(csv_alone + "/experiments.csv").find("\"\"world\"\""), std::string::npos);
  const auto edge = results(csv + "/runs.csv", "obstacle-edge");
  EXPECT_EQ(edge.size(), 8u);
  EXPECT_EQ(edge, results(csv_alone + "/runs.csv", ""));
  // The worlds differ (or the comparison above would prove little).
  EXPECT_NE(edge, results(csv + "/runs.csv", "invisible-edge"));
  remove_db(db);
  remove_db(alone);
  fs::remove_all(csv);
  fs::remove_all(csv_alone);
}

TEST(CliSweep, ShardsOfASweepMergeIntoTheWhole) {
  const std::string whole = scratch("whole.sqlite"), s1 = scratch("s1.sqlite"),
                    s2 = scratch("s2.sqlite"), merged = scratch("merged.sqlite"),
                    csv1 = scratch("csv_whole"), csv2 = scratch("csv_merged");
  for (const std::string& f : {whole, s1, s2, merged})
    remove_db(f);
  ASSERT_EQ(run({"experiment", "-", "--db", whole}, kSweep).status, 0);
  const Bounded first = run({"experiment", "-", "--db", s1, "--shard", "1/2"}, kSweep);
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("8 runs computed"), std::string::npos) << first.err;
  ASSERT_EQ(run({"experiment", "-", "--db", s2, "--shard", "2/2"}, kSweep).status, 0);
  const Bounded m = run({"merge", s1, s2, "--db", merged});
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.err, "intervote: 16 runs written, 0 duplicates, 2 experiments\n");
  ASSERT_EQ(run({"export", whole, "--csv", csv1}).status, 0);
  ASSERT_EQ(run({"export", merged, "--csv", csv2}).status, 0);
  for (const char* world : {"invisible-edge", "obstacle-edge"})
    EXPECT_EQ(results(csv1 + "/runs.csv", world), results(csv2 + "/runs.csv", world)) << world;
  for (const std::string& f : {whole, s1, s2, merged})
    remove_db(f);
  fs::remove_all(csv1);
  fs::remove_all(csv2);
}

TEST(CliSweep, BadWorldsNameTheField) {
  const std::string db = scratch("bad.sqlite");
  remove_db(db);
  const auto refused = [&](const std::string& worlds, const std::string& line) {
    const Bounded r = run({"experiment", "-", "--db", db, "--runs", "1"},
                          R"({"sim": {"width": 12}, "worlds": )" + worlds + "}");
    EXPECT_EQ(r.status, 2) << worlds << ": " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "intervote: " + line + "\n") << worlds;
  };
  refused(R"({"name": "a"})", "worlds: expected an array, got object");
  refused("[]", "worlds: no world given (leave the key out for one world)");
  refused(R"([{"sim": {}}])", "worlds[0].name: missing: each world of a sweep has a name");
  refused(R"([{"name": ""}])", "worlds[0].name: must not be empty");
  refused(R"([{"name": "a", "size": 3}])",
          "worlds[0].size: unknown key (expected one of: name, sim)");
  refused(R"([{"name": "a", "sim": 3}])", "worlds[0].sim: expected an object of simulator keys");
  refused(R"([{"name": "a"}, {"name": "a", "sim": {"step_limit": 9}}])",
          "worlds[1].name: \"a\" names worlds[0] already");
  refused(R"([{"name": "a"}, {"name": "b", "sim": {"width": 12}}])",
          "worlds[1]: the same world as worlds[0] (\"a\")");
  // A key of the world's own, and one that only the combination with "sim" makes wrong.
  refused(R"([{"name": "a", "sim": {"obstacle_share": 2}}])",
          "worlds[0].sim.obstacle_share: must be in [0, 1)");
  refused(R"([{"name": "a", "sim": {"target": {"x": 15, "y": 0}}}])",
          "worlds[0].sim.target.x: must be in [0, width) = [0, 12)");
  EXPECT_FALSE(fs::exists(db));  // refused before any file is made
}

#if !INTERVOTE_TEST_MPI
// A build without MPI says so (a build with it runs tests/experiment/mpi_sweep.sh).
TEST(CliSweep, MpiNeedsABuildWithMpi) {
  const std::string db = scratch("mpi.sqlite");
  const Bounded r = run({"experiment", "--db", db, "--runs", "1", "--mpi"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("intervote: mpi: this intervote was built without MPI", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(db));
}
#endif

}  // namespace
