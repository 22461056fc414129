// The CLI contract through the real binary: exact output keys and values, exit statuses,
// one-line errors naming the field, nothing on standard output on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `intervote ARGS` with `input` on standard input.
Outcome run(const std::string& args, const std::string& input = "") {
  // Unique names: ctest runs tests of this file in parallel processes.
  static int calls = 0;
  const std::string dir = ::testing::TempDir() + "intervote_cli_" + std::to_string(getpid()) + "_" +
                          std::to_string(calls++);
  const std::string in = dir + "_in.json", out = dir + "_out.txt", err = dir + "_err.txt";
  std::ofstream(in) << input;
  const std::string cmd =
      std::string(INTERVOTE_BIN) + " " + args + " <" + in + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(in.c_str());
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

std::string example(const std::string& name) {
  return std::string(INTERVOTE_EXAMPLES) + "/" + name;
}

nlohmann::json hull(double s0, double s1, double h0, double h1) {
  return {{"speed", {s0, s1}}, {"heading", {h0, h1}}};
}

// A failure: status 2, nothing on standard output, one line on standard error naming `field`.
void expect_input_error(const Outcome& r, const std::string& field) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find(field), std::string::npos) << "names " << field << ": " << r.err;
}

const char* kBase = R"({
  "domain": [{"name": "speed", "min": 0, "max": 3},
             {"name": "heading", "min": 0, "max": 360, "circular": true}],
  "behaviors": [{"name": "A", "propose": {"speed": [1, 2]}}])";

std::string with(const std::string& extra) {
  return std::string(kBase) + extra + "}";
}

// The experiment through the binary: a small run into SQLite, resumed (nothing recomputed),
// sharded and merged into the same runs, exported as CSV; bad arguments name the option.
TEST(CliExperiment, RunResumeShardMergeExport) {
  const std::string base = ::testing::TempDir() + "intervote_exp_" + std::to_string(getpid());
  const std::string all = base + "_all.sqlite", s1 = base + "_s1.sqlite", s2 = base + "_s2.sqlite",
                    merged = base + "_merged.sqlite", csv1 = base + "_csv_all",
                    csv2 = base + "_csv_m";
  for (const std::string& f : {all, s1, s2, merged})
    std::remove(f.c_str());
  const std::string args = " --runs 3 --methods no-indiff-1,median-after --rates 5,25 --seed 7";
  const Outcome first = run("experiment --db " + all + args + " --jobs 2");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.out.find("no-indiff-1"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("median-after"), std::string::npos) << first.out;
  EXPECT_NE(first.err.find("12 runs computed, 0 already stored"), std::string::npos) << first.err;
  const Outcome again = run("experiment --db " + all + args);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("0 runs computed, 12 already stored"), std::string::npos) << again.err;
  ASSERT_EQ(run("experiment --db " + s1 + args + " --shard 1/2").status, 0);
  ASSERT_EQ(run("experiment --db " + s2 + args + " --shard 2/2").status, 0);
  const Outcome m = run("merge " + s1 + " " + s2 + " --db " + merged);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NE(m.err.find("12 runs written"), std::string::npos) << m.err;
  ASSERT_EQ(run("export " + all + " --csv " + csv1).status, 0);
  ASSERT_EQ(run("export " + merged + " --csv " + csv2).status, 0);
  // The same runs, but for the wall-clock decision times: compare the columns before them.
  auto rows = [](const std::string& file) {
    std::vector<std::string> out;
    std::istringstream in(slurp(file));
    std::string header, line;
    std::getline(in, header);
    const std::size_t timing = std::count(
        header.begin(), header.begin() + static_cast<std::ptrdiff_t>(header.find("decision")), ',');
    while (std::getline(in, line)) {
      std::size_t at = 0;
      for (std::size_t k = 0; k < timing; ++k)
        at = line.find(',', at) + 1;
      out.push_back(line.substr(line.find(',') + 1, at - line.find(',') - 1));
    }
    return out;
  };
  const auto a = rows(csv1 + "/runs.csv"), b = rows(csv2 + "/runs.csv");
  EXPECT_EQ(a.size(), 12u);
  EXPECT_EQ(a, b);
  expect_input_error(run("experiment --db " + base + "_bad.sqlite --methods nope"), "methods");
  expect_input_error(run("experiment --db " + base + "_bad.sqlite --rates 5,x"), "rates");
  expect_input_error(run("experiment --db " + base + "_bad.sqlite --shard 3/2"), "shard");
  for (const std::string& f : {all, s1, s2, merged, base + "_bad.sqlite"})
    std::remove(f.c_str());
}

}  // namespace

TEST(CliDecide, IssueExampleToTheLetter) {
  const Outcome r = run("decide " + example("decide-basic.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // GoFast: speed [1,3] x any heading, minus heading [40,80] (one arc through the seam),
  // kept to speed <= 2.5. Goal and Avoid#1 are untouched by the restrictions.
  const nlohmann::json agenda = {
      {{"id", 0}, {"from", "GoFast"}, {"hull", hull(1, 2.5, 80, 40)}, {"kind", "box"}},
      {{"id", 1}, {"from", "Goal"}, {"hull", hull(1, 1, 20, 40)}, {"kind", "box"}},
      {{"id", 2}, {"from", "Avoid#1"}, {"hull", hull(0, 1, 120, 200)}, {"kind", "box"}}};
  EXPECT_EQ(j["agenda"], agenda);
  // GoFast (speed only, hausdorff/3): 0.5/3, 2/3, 2/3 -> [[0],[1,2]].
  // Goal: item 1 is its own (0); item 2: 1/3 + 160/180; item 0: 1.5/3 + 170/180.
  // Avoid#1: item 2 its own; item 1: 1/3 + 160/180; item 0: 1.5/3 + 320/... (farther).
  const nlohmann::json ballots = {{{"behavior", "GoFast"}, {"order", {{0}, {1, 2}}}},
                                  {{"behavior", "Goal"}, {"order", {{1}, {2}, {0}}}},
                                  {{"behavior", "Avoid#1"}, {"order", {{2}, {1}, {0}}}}};
  EXPECT_EQ(j["ballots"], ballots);
  // average ties: 0: 1+3+3 = 7; 1: 2.5+1+2 = 5.5; 2: 2.5+2+1 = 5.5; tie-break first -> 1.
  EXPECT_EQ(j["scores"], nlohmann::json({7, 5.5, 5.5}));
  EXPECT_EQ(j["winner"], 1);
  EXPECT_EQ(j["action"], nlohmann::json({{"speed", 1}, {"heading", 30}}));
  const nlohmann::json vetoes = {{{"behavior", "Avoid#1"}, {"restriction", 0}, {"removed", 0}},
                                 {{"behavior", "Avoid#1"}, {"restriction", 1}, {"removed", 0}}};
  EXPECT_EQ(j["vetoes"], vetoes);
  // Key order of the contract.
  EXPECT_NE(r.out.find(R"({"agenda":)"), std::string::npos);
  EXPECT_LT(r.out.find("\"ballots\""), r.out.find("\"scores\""));
  EXPECT_LT(r.out.find("\"winner\""), r.out.find("\"action\""));
  EXPECT_LT(r.out.find("\"action\""), r.out.find("\"vetoes\""));
  // Integral numbers print as integers.
  EXPECT_NE(r.out.find(R"("scores":[7,5.5,5.5])"), std::string::npos) << r.out;
}

TEST(CliDecide, ReadsStandardInput) {
  const Outcome file = run("decide " + example("decide-basic.json"));
  const Outcome in = run("decide -", slurp(example("decide-basic.json")));
  ASSERT_EQ(in.status, 0) << in.err;
  EXPECT_EQ(in.out, file.out);
}

TEST(CliDecide, ArcThroughTheSeamSplitsInTwo) {
  const Outcome r = run("decide " + example("circular-seam.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // [340, 20] minus [355, 5] leaves [5, 20] and [340, 355], in canonical (lo) order.
  const nlohmann::json agenda = {
      {{"id", 0}, {"from", "North"}, {"hull", hull(0, 3, 5, 20)}, {"kind", "box"}},
      {{"id", 1}, {"from", "North"}, {"hull", hull(0, 3, 340, 355)}, {"kind", "box"}},
      {{"id", 2}, {"from", "Avoid"}, {"hull", hull(0, 1, 90, 270)}, {"kind", "box"}}};
  EXPECT_EQ(j["agenda"], agenda);
  // North: both pieces at geodesic Hausdorff 25/180, Avoid's at 90/180. Avoid: its own first,
  // then both pieces tied (speed 2/3 + 172.5/180 each: half the gap of a 15-degree arc).
  EXPECT_EQ(j["ballots"][0]["order"], nlohmann::json({{0, 1}, {2}}));
  EXPECT_EQ(j["ballots"][1]["order"], nlohmann::json({{2}, {0, 1}}));
  EXPECT_EQ(j["scores"], nlohmann::json({4, 4, 4}));
  EXPECT_EQ(j["winner"], 0);
  EXPECT_EQ(j["action"], nlohmann::json({{"speed", 1.5}, {"heading", 12.5}}));
}

TEST(CliDecide, ArcBoundsPrintExactlyAsGiven) {
  // Bounds are selected, never shifted by the period: no 10.699999999999989.
  const Outcome r = run("decide -", R"({
    "domain": [{"name": "h", "min": 0, "max": 360, "circular": true}],
    "behaviors": [{"name": "A", "propose": {"h": [350.3, 10.7]}},
                  {"name": "B", "restrict": [{"forbid": {"box": {"h": [0.1, 5.55]}}}]}]})");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(R"("hull":{"h":[5.55,10.7]})"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("hull":{"h":[350.3,0.1]})"), std::string::npos) << r.out;
}

TEST(CliDecide, LockedDecisionIsNotAnError) {
  const Outcome r = run("decide " + example("locked.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["agenda"], nlohmann::json::array());
  EXPECT_TRUE(j["winner"].is_null());
  EXPECT_TRUE(j["action"].is_null());
  EXPECT_EQ(j["vetoes"][0]["removed"], 1);
}

TEST(CliDecide, SameSeedSameBytes) {
  const Outcome a = run("decide " + example("one-of-result.json"));
  const Outcome b = run("decide " + example("one-of-result.json"));
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(CliVote, PaperExamples) {
  Outcome r = run("vote " + example("vote-paper-one-per-behavior.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out),
            nlohmann::json::parse(R"({"scores": {"A": 6, "B": 5, "C": 7}, "winner": "B"})"));
  r = run("vote " + example("vote-paper-clones.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out),
            nlohmann::json::parse(
                R"({"scores": {"A": 12, "A1": 9, "A2": 6, "B": 7, "C": 11}, "winner": "A2"})"));
  EXPECT_EQ(r.out, R"({"scores":{"A":12,"A1":9,"A2":6,"B":7,"C":11},"winner":"A2"})"
                   "\n");
}

TEST(CliVote, TiedGroups) {
  // Ballot 1: A=1, B=C=2.5, D=4. Ballot 2: A=D=1.5, C=3, B=4.
  const Outcome r = run("vote " + example("vote-ties.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out),
            nlohmann::json::parse(
                R"({"scores": {"A": 2.5, "B": 6.5, "C": 5.5, "D": 5.5}, "winner": "A"})"));
  const Outcome m = run("vote -", R"({"alternatives": ["A", "B", "C", "D"],
    "ballots": [["A", ["B", "C"], "D"]], "vote": {"ties": "min"}})");
  EXPECT_EQ(nlohmann::json::parse(m.out)["scores"],
            nlohmann::json::parse(R"({"A": 1, "B": 2, "C": 2, "D": 4})"));
  const Outcome d = run("vote -", R"({"alternatives": ["A", "B", "C", "D"],
    "ballots": [["A", ["B", "C"], "D"]], "vote": {"ties": "dense"}})");
  EXPECT_EQ(nlohmann::json::parse(d.out)["scores"],
            nlohmann::json::parse(R"({"A": 1, "B": 2, "C": 2, "D": 3})"));
}

TEST(CliErrors, MalformedInputs) {
  expect_input_error(run("decide -", "{\"domain\": ["), "scenario");
  expect_input_error(run("decide -", with(R"(, "split": 3)")), "split");
  expect_input_error(run("decide -", with(R"(, "split": "halves")")), "split");
  expect_input_error(run("decide -", with(R"(, "splt": "pieces")")), "splt");
  expect_input_error(run("decide -", with(R"(, "vote": {"rule": "dictator"})")), "vote.rule");
  expect_input_error(run("decide -", with(R"(, "vote": {"ties": "coin"})")), "vote.ties");
  expect_input_error(run("decide -", with(R"(, "select": {"method": "best"})")), "select.method");
  expect_input_error(run("decide -", with(R"(, "preference": {"measure": "cosine"})")),
                     "preference.measure");
  expect_input_error(run("decide -", with(R"(, "current": {"speed": 9, "heading": 0})")),
                     "current.speed");
  // A number past the range of a double is refused by the JSON reader, naming the text.
  expect_input_error(run("decide -", with(R"(, "current": {"speed": 1e999, "heading": 0})")),
                     "1e999");
  expect_input_error(run("decide -", with(R"(, "method": "no-such")")), "method");
  // NaN is not JSON: a parse error.
  expect_input_error(run("decide -", with(R"(, "current": {"speed": NaN, "heading": 0})")),
                     "scenario");
  const std::string domain = R"("domain": [{"name": "speed", "min": 0, "max": 3},
             {"name": "heading", "min": 0, "max": 360, "circular": true}])";
  expect_input_error(
      run("decide -",
          "{" + domain + R"(, "behaviors": [{"name": "A", "propose": {"speed": [2, 1]}}]})"),
      "behaviors[0].propose.speed");
  expect_input_error(
      run("decide -", "{" + domain + R"(, "behaviors": [{"name": "A", "propose": {"spede": 1}}]})"),
      "behaviors[0].propose.spede");
  expect_input_error(
      run("decide -",
          "{" + domain + R"(, "behaviors": [{"name": "A", "propose": {"speed": "fast"}}]})"),
      "behaviors[0].propose.speed");
  expect_input_error(
      run("decide -",
          "{" + domain +
              R"(, "behaviors": [{"name": "A", "restrict": [{"forbid": {"box": {"heading": [1, 2, 3]}}}]}]})"),
      "behaviors[0].restrict[0].forbid.box.heading");
  expect_input_error(
      run("decide -",
          "{" + domain +
              R"(, "behaviors": [{"name": "A", "restrict": [{"forbid": {"blob": {}}}]}]})"),
      "behaviors[0].restrict[0].forbid.blob");
  expect_input_error(
      run("decide -", "{" + domain + R"(, "behaviors": [{"name": "A"}, {"name": "A"}]})"),
      "behaviors[1].name");
  expect_input_error(
      run("decide -", R"({"domain": [{"name": "s", "min": 2, "max": 1}], "behaviors": []})"),
      "domain[0]");
  expect_input_error(run("decide -", R"({"domain": [], "behaviors": []})"), "domain");
  expect_input_error(run("decide /nonexistent/scenario.json"), "/nonexistent/scenario.json");
  expect_input_error(run("vote -", R"({"alternatives": ["A", "B"], "ballots": [["A"]]})"),
                     "ballots[0]");
  expect_input_error(run("vote -", R"({"alternatives": ["A", "B"], "ballots": [["A", "C"]]})"),
                     "ballots[0][1]");
  expect_input_error(run("vote -", R"({"alternatives": ["A", "A"], "ballots": []})"),
                     "alternatives[1]");
}

TEST(CliErrors, AgendaCapIsALimitNotACrash) {
  const Outcome r = run("decide -", R"({"domain": [{"name": "speed", "min": 0, "max": 3}],
    "split": "boxes", "agenda_cap": 1,
    "behaviors": [{"name": "A", "propose": {"speed": [0, 3]},
                   "restrict": [{"forbid": {"box": {"speed": [1, 2]}}}]}]})");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("agenda cap"), std::string::npos) << r.err;
}

TEST(CliUsage, HelpVersionAndMissingCommand) {
  Outcome r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("decide"), std::string::npos);
  EXPECT_NE(r.out.find("vote"), std::string::npos);
  r = run("decide --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("FILE"), std::string::npos);
  r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("intervote 0."), std::string::npos);
  r = run("");
  EXPECT_EQ(r.status, 2);
  r = run("decide");
  EXPECT_EQ(r.status, 2);
  r = run("frobnicate");
  EXPECT_EQ(r.status, 2);
}
