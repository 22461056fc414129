// Determinism through the binary (docs/robustness.md): `decide` prints the same bytes run after
// run and whatever the environment says about threads (decide is single-threaded: it has no
// thread knob), and `experiment` stores the same runs rows for --jobs 1 and --jobs 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bounded_run.hpp"

namespace {

namespace fs = std::filesystem;
using intervote::test::Bounded;

std::string base() {
  return ::testing::TempDir() + "intervote_det_" + std::to_string(getpid());
}

Bounded run(const std::vector<std::string>& args,
            const std::vector<std::pair<std::string, std::string>>& env = {}) {
  static int calls = 0;
  return intervote::test::run_bounded(INTERVOTE_BIN, args, "/dev/null",
                                      base() + "_" + std::to_string(calls++), {512, 60}, env);
}

// Random tie-break among tied pieces and a uniform point: every draw of the generator shows.
const char* kRandom = R"({
  "domain": [{"name": "speed", "min": 0, "max": 3},
             {"name": "heading", "min": 0, "max": 360, "circular": true}],
  "current": {"speed": 1, "heading": 90},
  "behaviors": [
    {"name": "A", "propose": {"speed": [0, 3], "heading": [300, 60]},
     "restrict": [{"forbid": {"box": {"heading": [0, 10]}}},
                  {"forbid": {"box": {"speed": [1, 1.5]}}}]},
    {"name": "B", "propose": {"speed": [0.5, 2.5]}}],
  "vote": {"tiebreak": "random", "seed": 987654321},
  "select": {"method": "uniform"}
})";

TEST(Determinism, DecideIsByteIdenticalAcrossRunsAndEnvironments) {
  std::vector<std::string> files;
  for (const char* name : {"decide-basic.json", "circular-seam.json", "one-of-result.json",
                           "ring-split-policies.json", "locked.json"})
    files.push_back(std::string(INTERVOTE_EXAMPLES) + "/" + name);
#ifdef INTERVOTE_TEST_NLOPT
  files.push_back(std::string(INTERVOTE_EXAMPLES) + "/nonlinear-speed-tan-heading.json");
#endif
  const std::string random = base() + "_random.json";
  std::ofstream(random) << kRandom;
  files.push_back(random);
  // Thread counts a parallel runtime would read, and a heap that is filled with a pattern on
  // every allocation and free (an uninitialised read would change the output).
  const std::vector<std::vector<std::pair<std::string, std::string>>> envs{
      {},
      {{"OMP_NUM_THREADS", "1"}},
      {{"OMP_NUM_THREADS", "2"}, {"TBB_NUM_THREADS", "2"}},
      {{"OMP_NUM_THREADS", "16"}, {"MALLOC_PERTURB_", "165"}},
      {{"LC_ALL", "C.UTF-8"}, {"MALLOC_PERTURB_", "90"}}};
  for (const std::string& f : files) {
    const Bounded first = run({"decide", f});
    ASSERT_EQ(first.status, 0) << f << ": " << first.err;
    ASSERT_FALSE(first.out.empty());
    for (int again = 0; again < 2; ++again)
      for (const auto& env : envs) {
        const Bounded r = run({"decide", f}, env);
        EXPECT_EQ(r.status, 0) << f << ": " << r.err;
        EXPECT_EQ(r.out, first.out) << f << " under " << (env.empty() ? "" : env[0].first);
      }
  }
  fs::remove(random);
}

// runs.csv without the columns measured by the wall clock (decision times).
std::vector<std::string> runs_rows(const std::string& csv) {
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string c; std::getline(h, c, ',');)
    names.push_back(c);
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    std::stringstream l(line);
    std::string row, cell;
    for (std::size_t i = 0; std::getline(l, cell, ','); ++i)
      if (i < names.size() && names[i].rfind("decision_", 0) != 0 && names[i] != "experiment_id")
        row += cell + ",";
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST(Determinism, ExperimentRowsForOneAndTwoJobs) {
  const std::string args_seed = "11";
  std::vector<std::vector<std::string>> rows;
  for (const char* jobs : {"1", "2"}) {
    const std::string db = base() + "_jobs" + jobs + ".sqlite", csv = base() + "_csv" + jobs;
    fs::remove(db);
    fs::remove_all(csv);
    const Bounded r = run({"experiment", "--db", db, "--runs", "4", "--methods",
                           "no-indiff-1,median-before,one-of-result", "--rates", "5,25", "--seed",
                           args_seed, "--jobs", jobs});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("24 runs computed, 0 already stored"), std::string::npos) << r.err;
    const Bounded e = run({"export", db, "--csv", csv});
    ASSERT_EQ(e.status, 0) << e.err;
    rows.push_back(runs_rows(csv + "/runs.csv"));
    fs::remove(db);
    fs::remove_all(csv);
  }
  ASSERT_EQ(rows[0].size(), 24u);
  EXPECT_EQ(rows[0], rows[1]);
  // The rows vary between runs (identical rows would make the comparison empty).
  EXPECT_GT(std::set<std::string>(rows[0].begin(), rows[0].end()).size(), 12u);
}

}  // namespace
