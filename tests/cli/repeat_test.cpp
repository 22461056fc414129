// `decide --repeat N` through the binary: the output of a plain decide plus a last key "timing",
// for the examples, standard input, --pretty and a baseline; bad counts exit 2 naming --repeat.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bounded_run.hpp"

namespace {

using intervote::test::Bounded;

std::string scratch() {
  static int calls = 0;
  return ::testing::TempDir() + "intervote_repeat_" + std::to_string(getpid()) + "_" +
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

std::string example(const std::string& name) {
  return std::string(INTERVOTE_EXAMPLES) + "/" + name;
}

// The timing object of `out` is well formed for n decisions; returns `out` without it.
nlohmann::json check_timing(const std::string& out, std::size_t n) {
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_TRUE(j.contains("timing")) << out;
  const nlohmann::json t = j["timing"];
  EXPECT_EQ(t.size(), 4u) << t;
  EXPECT_EQ(t["decisions"], n);
  for (const char* key : {"cpu_us_mean", "cpu_us_min", "cpu_us_median"}) {
    EXPECT_TRUE(t[key].is_number()) << key << ": " << t;
    EXPECT_TRUE(std::isfinite(t[key].get<double>())) << key << ": " << t;
  }
  const double mean = t["cpu_us_mean"], min = t["cpu_us_min"], median = t["cpu_us_median"];
  EXPECT_LE(0.0, min);
  EXPECT_LE(min, median);
  EXPECT_LE(min, mean);
  j.erase("timing");
  return j;
}

// With --repeat 5 the output is the plain one, byte for byte, up to the last key "timing".
void expect_same_but_timing(const std::vector<std::string>& args, const std::string& input = "") {
  const Bounded plain = run(args, input);
  ASSERT_EQ(plain.status, 0) << plain.err;
  std::vector<std::string> repeated = args;
  repeated.insert(repeated.begin() + 1, {"--repeat", "5"});
  const Bounded r = run(repeated, input);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(check_timing(r.out, 5), nlohmann::json::parse(plain.out));
  const std::size_t timing = r.out.rfind("\"timing\"");
  ASSERT_NE(timing, std::string::npos);
  const std::string before = r.out.substr(0, timing);
  std::string plain_body = plain.out.substr(0, plain.out.rfind('}'));
  while (!plain_body.empty() && std::isspace(static_cast<unsigned char>(plain_body.back())))
    plain_body.pop_back();  // --pretty ends the last value with a new line
  EXPECT_EQ(before.substr(0, plain_body.size()), plain_body);
}

// A failure: status 2, nothing on standard output, one line on standard error naming --repeat.
void expect_refused(const std::string& value, const std::string& says) {
  const Bounded r = run({"decide", "--repeat", value, example("decide-basic.json")});
  EXPECT_EQ(r.status, 2) << value << ": " << r.err;
  EXPECT_EQ(r.out, "") << value;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find("repeat"), std::string::npos) << value << ": " << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << value << ": " << r.err;
}

}  // namespace

TEST(CliDecideRepeat, ExamplesGiveThePlainOutputAndTiming) {
  for (const char* name : {"decide-basic.json", "circular-seam.json", "locked.json",
                           "one-of-result.json", "ring-split-policies.json"}) {
    SCOPED_TRACE(name);
    expect_same_but_timing({"decide", example(name)});
  }
}

#ifdef INTERVOTE_TEST_HAVE_NLOPT
// A nonlinear `where` restriction: paved pieces, and the paving's witness search, each time.
TEST(CliDecideRepeat, NonlinearWhere) {
  expect_same_but_timing({"decide", example("nonlinear-speed-tan-heading.json")});
}
#endif

#ifdef INTERVOTE_TEST_HAVE_CGAL
// A polygon cut out of a proposal: exact polygon pieces, built anew each time.
TEST(CliDecideRepeat, Polygon) {
  expect_same_but_timing({"decide", "-"}, R"({
    "domain": [{"name": "x", "min": 0, "max": 10}, {"name": "y", "min": 0, "max": 10}],
    "current": {"x": 5, "y": 5},
    "behaviors": [
      {"name": "Wide", "propose": {"x": [0, 10], "y": [0, 10]}},
      {"name": "Wall", "propose": {"x": [2, 8], "y": [2, 8]},
       "restrict": [{"forbid": {"polygon": {"over": ["x", "y"],
                                            "points": [[1, 1], [9, 1], [5, 9]]}}}]}]})");
}
#endif

TEST(CliDecideRepeat, StandardInputPrettyAndBaseline) {
  std::ifstream in(example("decide-basic.json"));
  const std::string basic((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expect_same_but_timing({"decide", "-"}, basic);
  expect_same_but_timing({"decide", "--pretty", example("decide-basic.json")});
  nlohmann::json baseline = nlohmann::json::parse(basic);
  baseline["baseline"] = "priority";
  expect_same_but_timing({"decide", "-"}, baseline.dump());
  // The option may follow the file, and one repetition is a count like any other.
  const Bounded one = run({"decide", example("decide-basic.json"), "--repeat=1"});
  ASSERT_EQ(one.status, 0) << one.err;
  check_timing(one.out, 1);
}

TEST(CliDecideRepeat, BadCountsAreRefused) {
  expect_refused("0", "at least 1");
  expect_refused("-1", "at least 1");
  expect_refused("abc", "not a whole number");
  expect_refused("2.5", "not a whole number");
  expect_refused("1000001", "limit of 1000000");
  expect_refused("99999999999999999999999", "limit of 1000000");
  // No value at all is a usage error too.
  const Bounded none = run({"decide", example("decide-basic.json"), "--repeat"});
  EXPECT_EQ(none.status, 2) << none.err;
  EXPECT_EQ(none.out, "");
  // An invalid scenario is reported as without --repeat.
  const Bounded bad = run({"decide", "--repeat", "3", "-"}, "{\"domain\": [");
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("scenario"), std::string::npos) << bad.err;
}

TEST(CliDecideRepeat, HelpDescribesIt) {
  const Bounded r = run({"decide", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--repeat"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("thread CPU time"), std::string::npos) << r.out;
}
