// The CLI contract through the real binary: exact output keys and values, exit statuses,
// one-line errors naming the field, nothing on standard output on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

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
  // The tests of this file run one at a time in their process: no other thread calls system.
  const int raw = std::system(cmd.c_str());  // NOLINT(concurrency-mt-unsafe)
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

// A method of the configuration chooses its point selector, a solver's too (consensus, when the
// build has intervote::nlopt); an unknown one names the field, before any file is made.
TEST(CliExperiment, MethodsChooseTheirPointSelector) {
  const std::string db =
      ::testing::TempDir() + "intervote_selectors_" + std::to_string(getpid()) + ".sqlite";
  std::remove(db.c_str());
  const Outcome unknown = run("experiment - --db " + db + " --runs 1", R"({"methods": [
      {"name": "m", "preset": "median-after", "select": {"method": "closest"}}]})");
  expect_input_error(unknown, "methods[0].select.method");
  EXPECT_NE(unknown.err.find("unknown point selector 'closest'"), std::string::npos) << unknown.err;
  EXPECT_FALSE(std::ifstream(db).good());
  const Outcome consensus = run("experiment - --db " + db, R"({"methods": [
      {"name": "c", "preset": "median-after", "select": {"method": "consensus"}}],
      "rates": [15], "runs": 2})");
#ifdef INTERVOTE_TEST_NLOPT
  ASSERT_EQ(consensus.status, 0) << consensus.err;
  EXPECT_NE(consensus.out.find("\nc "), std::string::npos) << consensus.out;
  EXPECT_NE(consensus.err.find("2 runs computed"), std::string::npos) << consensus.err;
#else
  expect_input_error(consensus, "methods[0].select.method");
#endif
  for (const char* suffix : {"", "-wal", "-shm"})
    std::remove((db + suffix).c_str());
}

}  // namespace

TEST(CliDecide, BasicExampleToTheLetter) {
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

// intervote growth through the binary: hand-counted agendas in the CSV, the cap reported as a
// row (exit 0), the same CSV for the same seed but for the time and memory columns, and bad
// values named with exit status 2.
namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');)
      rows.back().push_back(f);
  }
  return rows;
}

}  // namespace

TEST(CliGrowth, CountsCapAndDeterminism) {
  const std::string csv = ::testing::TempDir() + "intervote_growth_" + std::to_string(getpid());
  // 3 slabs round-robin over two components: 3 x 2 boxes, each a piece; whole: one entry.
  Outcome r =
      run("growth --shapes interval,box --placements adversarial --components 2 "
          "--restrictions 3,8 --policies pieces,whole --agenda-cap 24 --csv " +
          csv);
  ASSERT_EQ(r.status, 0) << r.err;
  auto rows = csv_rows(slurp(csv));
  ASSERT_EQ(rows.size(), 1u + 2 * 2 * 2);
  EXPECT_EQ(rows[0][0], "shape");
  EXPECT_EQ(rows[0][7], "entries");
  // interval/pieces/3, interval/pieces/8 (5 x 5 = 25 boxes > 24: the cap), interval/whole/3, …
  EXPECT_EQ(rows[1][3] + "/" + rows[1][4] + "/" + rows[1][7] + "/" + rows[1][8], "pieces/3/6/6");
  EXPECT_EQ(rows[2][6], "cap");
  EXPECT_NE(rows[2].back().find("agenda cap of 24 exceeded"), std::string::npos);
  EXPECT_EQ(rows[3][3] + "/" + rows[3][7] + "/" + rows[3][8], "whole/1/6");
  EXPECT_FALSE(rows[1][11].empty());  // the program counts its heap
  // Box holes over two components: 1 + 3 (2 * 2 - 1) = 10 boxes, one piece.
  EXPECT_EQ(rows[5][0] + "/" + rows[5][3] + "/" + rows[5][7] + "/" + rows[5][8], "box/pieces/1/10");
  EXPECT_NE(r.out.find("| interval | adversarial | 2 | pieces | 6 | cap |"), std::string::npos)
      << r.out;

  const std::string args =
      "growth --shapes interval,box --components 1,3 --restrictions 1..3,20 --repeats 2 "
      "--seed 5 --csv ";
  ASSERT_EQ(run(args + csv).status, 0);
  auto a = csv_rows(slurp(csv));
  ASSERT_EQ(run(args + csv).status, 0);
  auto b = csv_rows(slurp(csv));
  ASSERT_EQ(a.size(), 1u + 2 * 2 * 2 * 4 * 4 * 2);
  for (auto* t : {&a, &b})
    for (auto& row : *t)
      row[10] = row[11] = "";  // micros, peak_bytes
  EXPECT_EQ(a, b);
  std::remove(csv.c_str());
}

#if defined(INTERVOTE_TEST_HAVE_CGAL) && defined(INTERVOTE_TEST_HAVE_NLOPT)
// Polygon bands alternate between x1 and x2: k bands give (ceil(k/2) + 1)(floor(k/2) + 1)
// pieces, also with a free third component (9 bands: 6 x 5; 16: 9 x 9). The predicate slabs of
// the first three levels have bounds on the paving's grid (1/64), so they split [0, 1] exactly:
// 3 slabs, 4 pieces; 7 slabs, 8 pieces.
TEST(CliGrowth, PolygonAndNonlinearShapes) {
  const std::string csv = ::testing::TempDir() + "intervote_growth_s_" + std::to_string(getpid());
  Outcome r =
      run("growth --shapes polygon,nonlinear --placements adversarial --components 1..3 "
          "--restrictions 3,7,9,16 --policies pieces --csv " +
          csv);
  ASSERT_EQ(r.status, 0) << r.err;
  std::map<std::string, std::string> entries;  // "shape/n/k" -> entries or status
  for (const auto& row : csv_rows(slurp(csv)))
    if (row.size() > 7)
      entries[row[0] + "/" + row[2] + "/" + row[4]] = row[6] == "ok" ? row[7] : row[6];
  EXPECT_EQ(entries["polygon/1/3"], "skipped");  // a polygon over one component
  for (const char* n : {"2", "3"}) {
    EXPECT_EQ(entries[std::string("polygon/") + n + "/3"], "6");
    EXPECT_EQ(entries[std::string("polygon/") + n + "/7"], "20");
    EXPECT_EQ(entries[std::string("polygon/") + n + "/9"], "30");
    EXPECT_EQ(entries[std::string("polygon/") + n + "/16"], "81");
  }
  EXPECT_EQ(entries["nonlinear/1/3"], "4");
  EXPECT_EQ(entries["nonlinear/1/7"], "8");
  std::remove(csv.c_str());
}
#endif

TEST(CliGrowth, BadValuesExitTwo) {
  const std::string csv = ::testing::TempDir() + "intervote_growth_e_" + std::to_string(getpid());
  expect_input_error(run("growth --restrictions 0 --csv " + csv), "restrictions");
  expect_input_error(run("growth --restrictions 1,x --csv " + csv), "restrictions");
  expect_input_error(run("growth --restrictions 1, --csv " + csv), "restrictions");
  expect_input_error(run("growth --components 3..1 --csv " + csv), "components");
  expect_input_error(run("growth --components 1..40 --csv " + csv), "components");
  expect_input_error(run("growth --shapes hexagon --csv " + csv), "shapes");
  expect_input_error(run("growth --policies split --csv " + csv), "policies");
  expect_input_error(run("growth --placements nested --csv " + csv), "placements");
  expect_input_error(run("growth --repeats 0 --csv " + csv), "repeats");
  expect_input_error(run("growth --agenda-cap 0 --csv " + csv), "agenda-cap");
  expect_input_error(run("growth --shapes box --csv /nonexistent/dir/g.csv"), "csv");
  EXPECT_EQ(run("growth").status, 2);  // --csv is required
  const Outcome help = run("growth --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--agenda-cap"), std::string::npos);
  EXPECT_NE(help.out.find("the other components unrestricted"), std::string::npos);
  std::remove(csv.c_str());
}
