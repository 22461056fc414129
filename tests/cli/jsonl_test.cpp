// `decide --jsonl` through the binary: a thousand lines of good, bad and blank lines give one
// output line per non-blank line, in order; each decision the same bytes as `decide` of that
// line alone, each error object what `decide` of that line says on standard error; the exit
// status is the gravest failure's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bounded_run.hpp"

namespace {

using intervote::test::Bounded;
using nlohmann::json;

std::string scratch() {
  static int calls = 0;
  return ::testing::TempDir() + "intervote_jsonl_" + std::to_string(getpid()) + "_" +
         std::to_string(calls++);
}

Bounded run(const std::vector<std::string>& args, const std::string& input = "") {
  const std::string base = scratch(), in = base + ".in";
  std::ofstream(in, std::ios::binary) << input;
  Bounded r = intervote::test::run_bounded(INTERVOTE_BIN, args, in, base, {512, 60});
  std::remove(in.c_str());
  return r;
}

json example(const std::string& name) {
  std::ifstream in(std::string(INTERVOTE_EXAMPLES) + "/" + name);
  return json::parse(in);
}

// Distinct good scenarios, one line each: the examples under split policies, point selectors,
// seeds and a baseline (a few dozen: each is also decided alone).
std::vector<std::string> good_lines() {
  std::vector<std::string> examples{"decide-basic.json", "circular-seam.json", "locked.json",
                                    "one-of-result.json", "ring-split-policies.json"};
#ifdef INTERVOTE_TEST_HAVE_NLOPT
  examples.push_back("nonlinear-speed-tan-heading.json");
#endif
  const std::vector<json> variants{
      json::object(),
      {{"split", "boxes"}},
      {{"split", "whole"}, {"select", {{"method", "closest-current"}}}},
      {{"split", "best-piece"}, {"vote", {{"tiebreak", "random"}, {"seed", 3}}}},
      {{"select", {{"method", "uniform"}}}, {"vote", {{"seed", 11}}}},
      {{"select", {{"method", "chebyshev"}, {"grid", 3}}}},
      {{"vote", {{"rule", "schulze"}}}},
      {{"baseline", "fusion"}}};
  std::vector<std::string> out;
  for (const std::string& name : examples)
    for (const json& v : variants) {
      json s = example(name);
      s.merge_patch(v);
      out.push_back(s.dump());
    }
  return out;
}

// Lines `decide` refuses: invalid input (status 2) and limits (status 3). Each on one line.
std::vector<std::string> bad_lines() {
  const std::string domain = R"("domain": [{"name": "speed", "min": 0, "max": 3}])";
  return {
      R"({"domain": [)",
      "[]",
      "{\"a\xff\": 1}",  // not UTF-8: the message must still be JSON
      "{" + domain + R"(, "behaviors": [{"name": "A", "propose": {"speed": [2, 1]}}]})",
      "{" + domain + R"(, "behaviors": [{"name": "A", "propose": {"speed": "1"}}]})",
      "{" + domain + R"(, "behaviors": [], "splt": "pieces"})",
      "{" + domain + R"(, "behaviors": [], "split": "pieces", "split": "boxes"})",
      "{" + domain + R"(, "current": {"speed": 4}, "behaviors": []})",
      "{" + domain +
          R"(, "split": "boxes", "agenda_cap": 1, "behaviors": [{"name": "A", )"
          R"("propose": {"speed": [0, 3]}, "restrict": [{"forbid": {"box": {"speed": [1, 2]}}}]}]})",
      std::string(70, '[') + std::string(70, ']'),
  };
}

// What `decide -` of `line` alone gives, as a line of --jsonl: its output, or its error as the
// error object of line `n` (its message line split at the field).
struct Alone {
  int status = 0;
  std::string out;  // the decision without its '\n', or the error line's "field: message"
};

std::string error_object(std::size_t n, const Alone& a, const std::string& field) {
  nlohmann::ordered_json e = {{"line", n}, {"status", a.status}};
  std::string message = a.out;
  if (!field.empty()) {
    e["field"] = field;
    message = message.substr(field.size() + 2);
  }
  e["message"] = message;
  return nlohmann::ordered_json{{"error", e}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

TEST(CliDecideJsonl, AThousandLinesMatchDecidingEachAlone) {
  const std::vector<std::string> good = good_lines(), bad = bad_lines();
  ASSERT_GE(good.size(), 40u);
  // Each distinct line decided alone, once.
  std::vector<Alone> good_alone, bad_alone;
  for (const std::string& g : good) {
    const Bounded r = run({"decide", "-"}, g);
    ASSERT_EQ(r.status, 0) << g << "\n" << r.err;
    ASSERT_EQ(r.out.back(), '\n');
    good_alone.push_back({0, r.out.substr(0, r.out.size() - 1)});
  }
  // The field each bad line's error names ("" for a limit), as `decide` reports it.
  const std::vector<std::string> fields{"scenario",
                                        "scenario",
                                        "scenario",
                                        "behaviors[0].propose.speed",
                                        "behaviors[0].propose.speed",
                                        "splt",
                                        "split",
                                        "current.speed",
                                        "",
                                        ""};
  ASSERT_EQ(fields.size(), bad.size());
  for (const auto* lines : {&good, &bad})
    for (const std::string& line : *lines)
      ASSERT_EQ(line.find('\n'), std::string::npos) << line;
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const Bounded r = run({"decide", "-"}, bad[k]);
    ASSERT_TRUE(r.status == 2 || r.status == 3) << bad[k] << "\n" << r.err;
    ASSERT_EQ(r.out, "");
    ASSERT_TRUE(r.err.starts_with("intervote: " + fields[k])) << r.err;
    bad_alone.push_back({r.status, r.err.substr(11, r.err.size() - 12)});
  }
  EXPECT_EQ(bad_alone[8].status, 3);  // the agenda cap
  EXPECT_EQ(bad_alone[9].status, 3);  // JSON nested past the limit

  // A thousand lines: mostly good, a fifth bad, some blank; some end in "\r\n", the last none.
  std::mt19937 rng(20240518);
  std::string input;
  std::vector<std::string> expected;  // one per non-blank line
  std::size_t goods = 0, bads = 0, blanks = 0;
  for (std::size_t n = 1; n <= 1000; ++n) {
    const std::size_t pick = rng() % 100;
    std::string line;
    if (pick < 5) {
      line = pick % 2 == 0 ? "" : " \t ";
      ++blanks;
    } else if (pick < 25) {
      const std::size_t k = rng() % bad.size();
      line = bad[k];
      expected.push_back(error_object(n, bad_alone[k], fields[k]));
      ++bads;
    } else {
      const std::size_t k = rng() % good.size();
      line = good[k] + (pick % 10 == 0 ? "\r" : "");
      expected.push_back(good_alone[k].out);
      ++goods;
    }
    input += line + (n < 1000 ? "\n" : "");
  }
  ASSERT_GT(blanks, 10u);
  ASSERT_GT(bads, 100u);
  ASSERT_GT(goods, 600u);

  const Bounded r = run({"decide", "--jsonl", "-"}, input);
  EXPECT_EQ(r.status, 3) << "a limit was hit on some line: " << r.err;
  EXPECT_EQ(r.err, "");
  std::vector<std::string> lines;
  std::istringstream out(r.out);
  for (std::string l; std::getline(out, l);)
    lines.push_back(l);
  ASSERT_EQ(lines.size(), expected.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i] != expected[i] && ++differ <= 5)
      ADD_FAILURE() << "output line " << i + 1 << ":\n  " << lines[i] << "\nexpected\n  "
                    << expected[i];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(r.out.back(), '\n');

  // The same stream from a file, byte for byte.
  const std::string file = scratch() + ".jsonl";
  std::ofstream(file, std::ios::binary) << input;
  const Bounded from_file = run({"decide", "--jsonl", file});
  EXPECT_EQ(from_file.status, 3);
  EXPECT_EQ(from_file.out, r.out);
  std::remove(file.c_str());
}

TEST(CliDecideJsonl, ExitStatusAndShape) {
  const std::string good = good_lines()[0];
  Bounded r = run({"decide", "--jsonl", "-"}, good + "\n\n" + good + "\n");
  EXPECT_EQ(r.status, 0) << r.err;
  const Bounded alone = run({"decide", "-"}, good);
  EXPECT_EQ(r.out, alone.out + alone.out);
  // Invalid input only: status 2, the error object with its line, field and message.
  r = run({"decide", "--jsonl", "-"}, good + "\n\n{\"domain\": 1}\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.out.substr(alone.out.size()),
      R"({"error":{"line":3,"status":2,"field":"domain","message":"expected an array, got number"}})"
      "\n");
  // Empty input: no line, status 0.
  r = run({"decide", "--jsonl", "-"}, "");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  // One line per output line: --pretty and --repeat do not go with it.
  for (const char* other : {"--pretty", "--repeat=2"}) {
    r = run({"decide", "--jsonl", other, "-"}, good);
    EXPECT_EQ(r.status, 2) << other;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
  }
  r = run({"decide", "--jsonl", "/nonexistent/stream.jsonl"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "intervote: /nonexistent/stream.jsonl: cannot open file\n");
  r = run({"decide", "--jsonl", ::testing::TempDir()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(": cannot read"), std::string::npos) << r.err;
}
