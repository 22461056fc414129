// Error and report messages through the binary, to the letter: option ranges named plainly,
// JSON syntax errors without the parser's internals, "any" offered where it is accepted, the
// domain's range for the current action, a baseline's decision without a winner, and counts
// in the singular when there is one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bounded_run.hpp"

namespace {

using intervote::test::Bounded;

std::string scratch() {
  static int calls = 0;
  return ::testing::TempDir() + "intervote_messages_" + std::to_string(getpid()) + "_" +
         std::to_string(calls++);
}

// `intervote ARGS` with `input` on standard input.
Bounded run(const std::vector<std::string>& args, const std::string& input = "") {
  const std::string base = scratch(), in = base + ".in";
  std::ofstream(in) << input;
  Bounded r = intervote::test::run_bounded(INTERVOTE_BIN, args, in, base, {512, 60});
  std::remove(in.c_str());
  return r;
}

// Status 2, nothing on standard output, and exactly this line on standard error.
void expect_refused(const Bounded& r, const std::string& line) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "intervote: " + line + "\n");
}

const std::string kDomain = R"("domain": [{"name": "speed", "min": 0, "max": 3},
  {"name": "heading", "min": 0, "max": 360, "circular": true}])";

}  // namespace

TEST(CliMessages, CountOptionsNameTheirRange) {
  const std::string db = scratch() + ".sqlite";
  auto experiment = [&](const std::string& option, const std::string& value) {
    return run({"experiment", "--db", db, option, value});
  };
  expect_refused(experiment("--runs", "-1"),
                 "--runs: -1 is not a whole number from 1 to 1000000000 (see --help)");
  expect_refused(experiment("--runs", "0"),
                 "--runs: 0 is not a whole number from 1 to 1000000000 (see --help)");
  expect_refused(experiment("--runs", "1000000001"),
                 "--runs: 1000000001 is not a whole number from 1 to 1000000000 (see --help)");
  expect_refused(experiment("--runs", "abc"),
                 "--runs: abc is not a whole number from 1 to 1000000000 (see --help)");
  expect_refused(experiment("--jobs", "0"),
                 "--jobs: 0 is not a whole number of 1 or more (see --help)");
  expect_refused(experiment("--jobs", "1.5"),
                 "--jobs: 1.5 is not a whole number of 1 or more (see --help)");
  // A negative seed used to wrap around to 2^64 - 1 and run.
  expect_refused(experiment("--seed", "-1"),
                 "--seed: -1 is not a whole number of 0 or more (see --help)");
  EXPECT_FALSE(std::ifstream(db).good()) << "refused before the database is made";
}

TEST(CliMessages, JsonSyntaxErrorsGiveLineAndColumn) {
  // One line: the column alone (a line of --jsonl reads the same).
  expect_refused(run({"decide", "-"}, R"({"domain": [)"),
                 "scenario: malformed JSON at column 13: unexpected end of input; expected '[', "
                 "'{', or a literal");
  expect_refused(run({"decide", "-"}, "{\n  \"domain\": NaN}"),
                 "scenario: malformed JSON at line 2, column 13: invalid literal");
  expect_refused(run({"decide", "-"}, "{\"a\": 1,\n\n}"),
                 "scenario: malformed JSON at line 3, column 1: unexpected '}'; expected string "
                 "literal");
  // The parser stops three bytes into the trailing word, where it knows it is no literal.
  expect_refused(run({"decide", "-"}, "{} trailing"),
                 "scenario: malformed JSON at column 6: invalid literal; expected end of input");
  expect_refused(run({"decide", "-"}, "[1e999]"),
                 "scenario: unreadable JSON: number overflow parsing '1e999'");
  expect_refused(run({"vote", "-"}, "{\"alternatives\" [}"),
                 "ballots file: malformed JSON at column 17: unexpected '['; expected ':'");
}

TEST(CliMessages, ProposalValuesOfferAny) {
  auto propose = [&](const std::string& value) {
    return run(
        {"decide", "-"},
        "{" + kDomain + R"(, "behaviors": [{"name": "A", "propose": {"speed": )" + value + "}}]}");
  };
  expect_refused(propose(R"("1")"),
                 "behaviors[0].propose.speed: expected a number, an interval "
                 "[lo, hi] or \"any\", got the string \"1\"");
  expect_refused(propose("[1, 2, 3]"),
                 "behaviors[0].propose.speed: expected a number, an "
                 "interval [lo, hi] or \"any\", got an array of 3");
  expect_refused(propose("true"),
                 "behaviors[0].propose.speed: expected a number, an interval "
                 "[lo, hi] or \"any\", got boolean");
  EXPECT_EQ(propose(R"("any")").status, 0);
  // A box has no "any" (its components not named span the domain): not offered.
  expect_refused(
      run({"decide", "-"},
          "{" + kDomain +
              R"(, "behaviors": [{"name": "A", "restrict": [{"keep": {"box": {"speed": "any"}}}]}]})"),
      "behaviors[0].restrict[0].keep.box.speed: expected a number or an interval [lo, hi], got "
      "the string \"any\"");
}

TEST(CliMessages, CurrentOutsideTheDomainGivesItsRange) {
  auto current = [&](const std::string& values) {
    return run({"decide", "-"}, "{" + kDomain + R"(, "current": )" + values +
                                    R"(, "behaviors": [{"name": "A", "propose": {}}]})");
  };
  expect_refused(current(R"({"speed": 3.5, "heading": 0})"),
                 "current.speed: outside the domain [0, 3] of 'speed'");
  expect_refused(current(R"({"speed": 1, "heading": -0.25})"),
                 "current.heading: outside the domain [0, 360] of 'heading'");
}

// A baseline has no agenda, so no winner: the output leaves the key out (a null winner is a
// locked vote) and says which baseline decided; a locked baseline has a null action.
TEST(CliMessages, BaselineDecisionHasNoWinner) {
  const std::string head = R"({"domain": [{"name": "x", "min": 0, "max": 10}],
    "behaviors": [{"name": "A", "propose": {"x": 2}}, {"name": "B", "propose": {"x": 6}}])";
  Bounded r = run({"decide", "-"}, head + R"(, "baseline": "fusion"})");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, R"({"agenda":[],"ballots":[],"scores":[],"action":{"x":4},"vetoes":[],)"
                   R"("baseline":"fusion"})"
                   "\n");
  r = run({"decide", "-"},
          R"({"domain": [{"name": "x", "min": 0, "max": 10}], "baseline": "priority",
    "behaviors": [{"name": "W", "restrict": [{"forbid": {"box": {"x": [-1, 11]}}}]}]})");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json locked = nlohmann::json::parse(r.out);
  EXPECT_FALSE(locked.contains("winner")) << r.out;
  EXPECT_TRUE(locked["action"].is_null()) << r.out;
  EXPECT_EQ(locked["baseline"], "priority");
  // The vote keeps its winner, null when locked.
  r = run({"decide", "-"}, head + R"(, "vote": {"tiebreak": "first"}})");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["winner"], 0) << r.out;
}

TEST(CliMessages, CountsOfOneAreSingular) {
  const std::string base = scratch();
  const std::string one = base + "_one.sqlite", merged = base + "_merged.sqlite";
  Bounded r =
      run({"experiment", "--db", one, "--runs", "1", "--methods", "median-after", "--rates", "5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("intervote: 1 run computed, 0 already stored, in "), std::string::npos)
      << r.err;
  r = run({"merge", one, "--db", merged});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "intervote: 1 run written, 0 duplicates, 1 experiment\n");
  r = run({"merge", one, "--db", merged});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "intervote: 0 runs written, 1 duplicate, 1 experiment\n");
  for (const std::string& f : {one, merged})
    for (const char* suffix : {"", "-wal", "-shm"})
      std::remove((f + suffix).c_str());
}
