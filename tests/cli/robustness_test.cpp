// Hostile input through the real binary (docs/robustness.md): each case gives the documented
// outcome — exit status, the field or limit named, or the documented result — under an
// address-space and CPU-time bound (bounded_run.hpp). Large inputs are generated here.
#include <gtest/gtest.h>
#include <sys/types.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "bounded_run.hpp"

namespace {

namespace fs = std::filesystem;
using intervote::test::Bound;
using intervote::test::Bounded;

// A scratch directory per test process (ctest runs the tests of this file in parallel).
const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path p = fs::path(::testing::TempDir()) / ("intervote_robust_" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return dir;
}

std::string scratch_file(const std::string& name) {
  return (scratch() / name).string();
}

// "s7": a name per call (a literal + std::to_string trips a false -Wrestrict in GCC 12).
std::string numbered(char prefix, int k) {
  std::string s(1, prefix);
  s += std::to_string(k);
  return s;
}

std::string write(const std::string& name, const std::string& text) {
  std::string path = scratch_file(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// `intervote decide FILE` on a scenario written to a file, under `bound`.
Bounded decide(const std::string& scenario, Bound bound = {}) {
  static int calls = 0;
  const std::string name = numbered('s', calls++);
  const std::string file = write(name + ".json", scenario);
  Bounded r = intervote::test::run_bounded(INTERVOTE_BIN, {"decide", file}, "/dev/null",
                                           scratch_file(name), bound);
  fs::remove(file);
  return r;
}

Bounded run_args(const std::vector<std::string>& args, const std::string& stdin_path,
                 Bound bound = {}) {
  static int calls = 0;
  return intervote::test::run_bounded(INTERVOTE_BIN, args, stdin_path,
                                      scratch_file(numbered('r', calls++)), bound);
}

// Exit `status`, nothing on standard output, one line on standard error holding `what`.
void expect_error(const Bounded& r, int status, const std::string& what) {
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << " (a resource bound)";
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << "names " << what << ": " << r.err;
}

nlohmann::json expect_decision(const Bounded& r) {
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << " (a resource bound)";
  EXPECT_EQ(r.status, 0) << r.err;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what();
    return {};
  }
}

const std::string kDomain = R"("domain": [{"name": "speed", "min": 0, "max": 3},
  {"name": "heading", "min": 0, "max": 360, "circular": true}])";

std::string scenario(const std::string& behaviors, const std::string& extra = "") {
  return "{" + kDomain + R"(, "behaviors": )" + behaviors + extra + "}";
}

// --- The file itself -------------------------------------------------------------------------

TEST(RobustInput, MalformedDocuments) {
  expect_error(decide(""), 2, "scenario: malformed JSON");
  expect_error(decide("{\"domain\": ["), 2, "scenario: malformed JSON");
  expect_error(decide(scenario("[]") + " trailing"), 2, "scenario: malformed JSON");
  expect_error(decide("\x89PNG\r\n\x1a\n"), 2, "scenario: malformed JSON");
  // Invalid UTF-8 inside a string.
  expect_error(decide(scenario(R"([{"name": "A\xff"}])")), 2, "scenario: malformed JSON");
  expect_error(decide("[]"), 2, "scenario: expected an object, got array");
  expect_error(decide("null"), 2, "scenario: expected an object, got null");
}

TEST(RobustInput, WrongTypesNameTheField) {
  expect_error(decide(R"({"domain": "speed", "behaviors": []})"), 2,
               "domain: expected an array, got string");
  expect_error(decide(R"({"domain": [{"name": "s", "min": "0", "max": 1}], "behaviors": []})"), 2,
               "domain[0].min: expected a number, got string");
  expect_error(
      decide(R"({"domain": [{"name": "s", "min": 0, "max": 1, "circular": 1}], "behaviors": []})"),
      2, "domain[0].circular: expected true or false, got number");
  expect_error(decide(scenario("{}")), 2, "behaviors: expected an array, got object");
  expect_error(decide(scenario(R"([{"name": 5}])")), 2,
               "behaviors[0].name: expected a string, got number");
  expect_error(decide(scenario(R"([{"name": "A", "restrict": {}}])")), 2,
               "behaviors[0].restrict: expected an array, got object");
  expect_error(decide(scenario("[]", R"(, "agenda_cap": 1.5)")), 2, "agenda_cap: expected a");
  expect_error(decide(scenario("[]", R"(, "vote": {"seed": -1})")), 2, "vote.seed: expected a");
  expect_error(decide(scenario("[]", R"(, "fallback": "yes")")), 2,
               "fallback: expected true or false, got string");
}

TEST(RobustInput, DeepNestingIsALimit) {
  // 64 levels are read (the document, then 63 arrays: the reader then says what it expected) ...
  std::string ok = R"({"domain": )" + std::string(63, '[') + std::string(63, ']') + "}";
  expect_error(decide(ok), 2, "domain[0]: expected an object, got array");
  // ... 65 are refused while parsing, naming where, and so are a million.
  std::string deep = R"({"domain": )" + std::string(64, '[') + std::string(64, ']') + "}";
  expect_error(decide(deep), 3, "JSON nested deeper than the limit of 64 levels");
  const std::size_t n = 1000000;
  std::string huge = R"({"behaviors": [{"name": "A", "propose": )" + std::string(n, '[') +
                     std::string(n, ']') + "}]}";
  const Bounded r = decide(huge, {256, 10});
  expect_error(r, 3, "JSON nested deeper than the limit of 64 levels");
  EXPECT_EQ(r.err.rfind("intervote: behaviors[0].propose[0][0][0]", 0), 0u) << r.err;
}

TEST(RobustInput, DuplicateKeysAreErrors) {
  // JSON leaves duplicate keys undefined; nlohmann would keep the last one silently.
  expect_error(decide(scenario("[]", R"(, "split": "whole", "split": "pieces")")), 2,
               "split: duplicate key");
  expect_error(decide(scenario(R"([{"name": "A", "propose": {"speed": 1, "speed": 2}}])")), 2,
               "behaviors[0].propose.speed: duplicate key");
  expect_error(decide(R"({"domain": [{"name": "s", "min": 0, "max": 1, "min": 0}],
                          "behaviors": []})"),
               2, "domain[0].min: duplicate key");
  // The same key in two objects is not a duplicate.
  expect_decision(decide(scenario(R"([{"name": "A", "propose": {"speed": 1}},
                                      {"name": "B", "propose": {"speed": 2}}])")));
}

TEST(RobustInput, DuplicateNames) {
  expect_error(decide(R"({"domain": [{"name": "x", "min": 0, "max": 1},
                                     {"name": "x", "min": 0, "max": 2}], "behaviors": []})"),
               2, "domain[1].name: duplicate component name 'x'");
  expect_error(decide(scenario(R"([{"name": "A"}, {"name": "B"}, {"name": "A"}])")), 2,
               "behaviors[2].name: duplicate behavior name 'A'");
}

TEST(RobustInput, UnknownKeysAnywhereAreNamed) {
  expect_error(decide(scenario("[]", R"(, "splt": "pieces")")), 2, "splt: unknown key");
  expect_error(decide(R"({"domain": [{"name": "s", "min": 0, "max": 1, "circ": true}],
                          "behaviors": []})"),
               2, "domain[0].circ: unknown key");
  expect_error(decide(scenario(R"([{"name": "A", "restrictions": []}])")), 2,
               "behaviors[0].restrictions: unknown key");
  expect_error(decide(scenario(R"([{"name": "A", "propose": {"sped": 1}}])")), 2,
               "behaviors[0].propose.sped: unknown component 'sped'");
  expect_error(decide(scenario(R"([{"name": "A", "restrict": [{"forbid": {"box": {"x": 1}}}]}])")),
               2, "behaviors[0].restrict[0].forbid.box.x: unknown component 'x'");
  expect_error(decide(scenario(R"([{"name": "A", "restrict": [{"forbid": {"box": {}},
                                   "hard": true}]}])")),
               2, "behaviors[0].restrict[0].hard: unknown key");
  expect_error(decide(scenario("[]", R"(, "vote": {"seeds": 1})")), 2, "vote.seeds: unknown key");
  expect_error(decide(scenario("[]", R"(, "select": {"sigm": 1})")), 2, "select.sigm: unknown key");
  expect_error(decide(scenario("[]", R"(, "preference": {"measur": "median"})")), 2,
               "preference.measur: unknown key");
  const std::string ballots =
      write("ballots.json", R"({"alternatives": ["A"], "ballots": [], "rules": 1})");
  expect_error(run_args({"vote", ballots}, "/dev/null"), 2, "rules: unknown key");
  const std::string config = write("config.json", R"({"wrold": {}})");
  expect_error(run_args({"experiment", "--db", scratch_file("unused.sqlite"), config}, "/dev/null"),
               2, "config.wrold: unknown key");
}

TEST(RobustInput, HugeFileIsRefusedBeforeReading) {
  // A sparse file past the 256 MiB limit: refused by its size, under a 64 MiB address space and
  // a second of CPU (reading it would take neither).
  const std::string big = scratch_file("huge.json");
  { std::ofstream(big) << "{"; }
  fs::resize_file(big, (std::uintmax_t{256} << 20) + 1);
  expect_error(run_args({"decide", big}, "/dev/null", {64, 1}), 3,
               big + ": input larger than the limit of 256 MiB");
  // On standard input it is read up to the limit, then refused: one 256 MiB buffer (and its
  // growth) at most.
  expect_error(run_args({"decide", "-"}, big, {800, 10}), 3,
               "<stdin>: input larger than the limit of 256 MiB");
  // A file of exactly the limit is read (and is then malformed: a '{' and zero bytes).
  fs::resize_file(big, std::uintmax_t{256} << 20);
  expect_error(run_args({"decide", big}, "/dev/null", {800, 20}), 2, "scenario: malformed JSON");
  fs::remove(big);
}

// --- Numbers ---------------------------------------------------------------------------------

TEST(RobustInput, NonFiniteNumbersAreNotJson) {
  for (const char* v : {"NaN", "nan", "Infinity", "-Infinity", "inf"})
    expect_error(
        decide(scenario(R"([{"name": "A", "propose": {"speed": )" + std::string(v) + "}}]")), 2,
        "scenario: malformed JSON");
  expect_error(decide(scenario(R"([{"name": "A", "propose": {"speed": 1e999}}])")), 2, "1e999");
  expect_error(decide(scenario(R"([{"name": "A", "propose": {"speed": -1e999}}])")), 2, "1e999");
}

TEST(RobustInput, HugeBoundsAreExactOrRefused) {
  // A width past the largest double is refused ...
  expect_error(decide(R"({"domain": [{"name": "x", "min": -1e308, "max": 1e308}],
                          "behaviors": []})"),
               2, "domain[0]: width max - min overflows");
  // ... one below it is exact: A proposes [1e307, 1e308] and forbids (2e307, 3e307); Hausdorff
  // distances 8e307 and 2e307 of the width 1e308 rank the upper piece first.
  const nlohmann::json j = expect_decision(decide(R"({"domain": [{"name": "x", "min": 0,
      "max": 1e308}], "behaviors": [{"name": "A", "propose": {"x": [1e307, 1e308]},
      "restrict": [{"forbid": {"box": {"x": [2e307, 3e307]}}}]}], "vote": {"tiebreak": "first"}})"));
  ASSERT_EQ(j["agenda"].size(), 2u);
  EXPECT_EQ(j["agenda"][0]["hull"]["x"], nlohmann::json({1e307, 2e307}));
  EXPECT_EQ(j["agenda"][1]["hull"]["x"], nlohmann::json({3e307, 1e308}));
  EXPECT_EQ(j["ballots"][0]["order"], nlohmann::json({{1}, {0}}));
  EXPECT_EQ(j["winner"], 1);
  EXPECT_EQ(j["action"]["x"].get<double>(), 3e307 + (1e308 - 3e307) / 2);
  // Outside the domain, even by a little: an error naming the field, never a clamp.
  expect_error(decide(R"({"domain": [{"name": "x", "min": 0, "max": 1e308}],
      "behaviors": [{"name": "A", "propose": {"x": [0, 1.0000000000000002e308]}}]})"),
               2, "behaviors[0].propose.x");
}

TEST(RobustInput, SubnormalBoundsAreExact) {
  // A domain one subnormal step wide, and subnormal bounds in a unit domain.
  nlohmann::json j = expect_decision(decide(R"({"domain": [{"name": "x", "min": 0,
      "max": 5e-324}], "behaviors": [{"name": "A", "propose": {"x": [5e-324, 5e-324]}}]})"));
  ASSERT_EQ(j["agenda"].size(), 1u);
  EXPECT_EQ(j["agenda"][0]["hull"]["x"], nlohmann::json({5e-324, 5e-324}));
  EXPECT_EQ(j["action"]["x"].get<double>(), 5e-324);
  j = expect_decision(decide(R"({"domain": [{"name": "x", "min": 0, "max": 1}],
      "behaviors": [{"name": "A", "propose": {"x": [0, 1e-320]},
                     "restrict": [{"forbid": {"box": {"x": [5e-324, 1e-321]}}}]}],
      "vote": {"tiebreak": "first"}})"));
  ASSERT_EQ(j["agenda"].size(), 2u);  // [0, 5e-324] and [1e-321, 1e-320]: Table 1, exactly
  EXPECT_EQ(j["agenda"][0]["hull"]["x"], nlohmann::json({0, 5e-324}));
  EXPECT_EQ(j["agenda"][1]["hull"]["x"], nlohmann::json({1e-321, 1e-320}));
}

TEST(RobustInput, LoAboveHiOnALinearComponent) {
  expect_error(decide(scenario(R"([{"name": "A", "propose": {"speed": [2, 1]}}])")), 2,
               "behaviors[0].propose.speed: lo > hi on a linear component");
  expect_error(
      decide(scenario(R"([{"name": "A", "restrict": [{"forbid": {"box": {"speed": [2, 1]}}}]}])")),
      2, "behaviors[0].restrict[0].forbid.box.speed: lo > hi on a linear component");
  // On a circle it is an arc through the seam, not an error.
  const nlohmann::json j =
      expect_decision(decide(scenario(R"([{"name": "A", "propose": {"heading": [350, 10]}}])")));
  EXPECT_EQ(j["agenda"][0]["hull"]["heading"], nlohmann::json({350, 10}));
}

TEST(RobustInput, ZeroComponentsAndEmptyLists) {
  expect_error(decide(R"({"domain": [], "behaviors": []})"), 2,
               "domain: needs at least one component");
  // No behaviours: an empty agenda, a locked decision (status 0).
  const nlohmann::json j = expect_decision(decide(scenario("[]")));
  EXPECT_EQ(j["agenda"], nlohmann::json::array());
  EXPECT_TRUE(j["winner"].is_null());
  EXPECT_TRUE(j["action"].is_null());
}

// --- Size ------------------------------------------------------------------------------------

std::string behaviors(std::size_t n, bool all_propose) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ",";
    s += R"({"name": "b)";
    s += std::to_string(i);
    s += "\"";
    if (all_propose || i == 0) s += R"(, "propose": {"speed": [)" + std::to_string(i % 3) + ", 3]}";
    s += "}";
  }
  return s + "]";
}

TEST(RobustInput, TenThousandBehaviors) {
  // One proposal: 10 000 ballots over one entry, the entry wins, its median is the action.
  const nlohmann::json j = expect_decision(decide(scenario(behaviors(10000, false)), {512, 60}));
  ASSERT_EQ(j["ballots"].size(), 10000u);
  EXPECT_EQ(j["ballots"][9999], nlohmann::json::parse(R"({"behavior": "b9999", "order": [[0]]})"));
  EXPECT_EQ(j["scores"], nlohmann::json({10000}));
  EXPECT_EQ(j["action"], nlohmann::json::parse(R"({"speed": 1.5, "heading": 180})"));
  // 10 000 proposals: 10^8 measures, past the measure cap of 2^22; refused before any is made.
  expect_error(decide(scenario(behaviors(10000, true)), {512, 60}), 3,
               "measure cap of 4194304 exceeded: 10000 behaviors x 10000 agenda alternatives");
}

TEST(RobustInput, AMillionRestrictions) {
  // One behaviour proposes speed [0, 3] and restricts it a million times: forbid [2, 3], then
  // [2 + k 1e-6, 3], all right of what is left. One entry, speed [0, 2]; a million vetoes.
  std::string s = "{" + kDomain + R"(, "behaviors": [{"name": "A", "propose": {"speed": [0, 3]},
                   "restrict": [)";
  char buf[64];
  for (int k = 0; k < 1000000; ++k) {
    std::snprintf(buf, sizeof buf, R"(%s{"forbid": {"box": {"speed": [%.6f, 3]}}})", k ? "," : "",
                  2 + k * 1e-6);
    s += buf;
  }
  s += "]}]}";
  const nlohmann::json j = expect_decision(decide(s, {2048, 120}));
  ASSERT_EQ(j["agenda"].size(), 1u);
  EXPECT_EQ(j["agenda"][0]["hull"],
            nlohmann::json::parse(R"({"speed": [0, 2], "heading": [0, 360]})"));
  EXPECT_EQ(j["action"], nlohmann::json::parse(R"({"speed": 1, "heading": 180})"));
  ASSERT_EQ(j["vetoes"].size(), 1000000u);
  EXPECT_EQ(j["vetoes"][999999],
            nlohmann::json::parse(R"({"behavior": "A", "restriction": 999999, "removed": 0})"));
}

TEST(RobustInput, SplittingEveryPieceStopsAtTheAgendaCap) {
  // x in [0, 1000], y in [0, 1000], linear. 400 disjoint slabs across y leave 401 boxes; each
  // slab across x then splits every box in two: after the m-th there are 401 (m + 1) boxes,
  // past the default cap of 100 000 at m = 249 (100 250 boxes), restriction 400 + 248.
  std::string r;
  for (int k = 0; k < 400; ++k)
    r += (k ? "," : "") + std::string(R"({"forbid": {"box": {"y": [)") + std::to_string(2 * k + 1) +
         ", " + std::to_string(2 * k + 2) + "]}}}";
  for (int k = 0; k < 400; ++k)
    r += R"(,{"forbid": {"box": {"x": [)" + std::to_string(2 * k + 1) + ", " +
         std::to_string(2 * k + 2) + "]}}}";
  const std::string s = R"({"domain": [{"name": "x", "min": 0, "max": 1000},
      {"name": "y", "min": 0, "max": 1000}], "behaviors": [{"name": "A", "propose": {},
      "restrict": [)" + r +
                        "]}]}";
  expect_error(decide(s, {1024, 60}), 3,
               "agenda cap of 100000 exceeded: 100250 cells after behaviors[0].restrict[648]");
}

TEST(RobustInput, JokerProductStopsAtTheAgendaCap) {
  // 2000 behaviours give speed values, 2000 heading values; the product method completes each
  // one's indifferent component with every value of the others: 2 x 2000 x 2000 = 8 million
  // alternatives (gigabytes), refused before they are built.
  std::string b = "[";
  for (int k = 0; k < 4000; ++k) {
    const std::string v = std::to_string(k < 2000 ? k * 0.0015 : (k - 2000) * 0.18);
    if (k) b += ",";
    b += R"({"name": "b)";
    b += std::to_string(k);
    b += k < 2000 ? R"(", "propose": {"speed": )" : R"(", "propose": {"heading": )";
    b += v;
    b += "}}";
  }
  b += "]";
  expect_error(decide(scenario(b, R"(, "method": "product")"), {512, 30}), 3,
               "agenda cap of 100000 exceeded: the Joker product proposes more alternatives");
}

TEST(RobustInput, EmptyAfterRestriction) {
  // Kept outside the proposal, and kept outside the domain: a locked decision, status 0.
  for (const char* keep : {R"({"speed": [0, 1]})", R"({"speed": [5, 6]})"}) {
    const nlohmann::json j = expect_decision(decide(
        scenario(R"([{"name": "A", "propose": {"speed": [2, 3]}, "restrict": [{"keep": {"box": )" +
                 std::string(keep) + "}}]}]")));
    EXPECT_EQ(j["agenda"], nlohmann::json::array());
    EXPECT_TRUE(j["winner"].is_null());
    EXPECT_TRUE(j["action"].is_null());
    EXPECT_EQ(j["vetoes"][0]["removed"], 1);
  }
}

// --- Solvers ---------------------------------------------------------------------------------

#ifdef INTERVOTE_TEST_CGAL
TEST(RobustInput, DegenerateAndSelfIntersectingPolygons) {
  auto polygon = [](const std::string& points) {
    return scenario(R"([{"name": "A", "restrict": [{"forbid": {"polygon":
        {"over": ["speed", "heading"], "points": )" +
                    points + "}}}]}]");
  };
  const std::string f = "behaviors[0].restrict[0].forbid.polygon.points";
  expect_error(decide(polygon("[[0, 0], [1, 1], [1, 0], [0, 1]]")), 2, f);          // a bow tie
  expect_error(decide(polygon("[[0, 0], [1, 1], [2, 2]]")), 2, f);                  // zero area
  expect_error(decide(polygon("[[0, 0], [1, 1]]")), 2, f);                          // two vertices
  expect_error(decide(polygon("[[0, 0], [1, 0], [1, 0], [0, 1]]")), 2, f + "[2]");  // repeated
  expect_error(decide(polygon("[]")), 2, f);
}
#endif

#ifdef INTERVOTE_TEST_NLOPT
std::string where(const char* predicate, const char* extra = "") {
  std::string b =
      R"([{"name": "A", "propose": {"speed": [0, 3]}, "restrict": [{"keep": {"where": ")";
  b += predicate;
  b += R"("}}]}])";
  return scenario(b, extra);
}

TEST(RobustInput, ExpressionsThatDivideByZero) {
  // 1 / (speed - 1) > 0 holds for speed > 1; at speed = 1 it is undefined (never admitted).
  const nlohmann::json j = expect_decision(decide(where("1 / (speed - 1) > 0"), {512, 30}));
  ASSERT_EQ(j["agenda"].size(), 1u);
  const double lo = j["agenda"][0]["hull"]["speed"][0];
  EXPECT_EQ(j["agenda"][0]["hull"]["speed"][1], 3);
  // The paving's outer hull holds the set and is within one cell (1/64 of the width) of it.
  EXPECT_GE(lo, 1.0 - 3.0 / 64);
  EXPECT_LE(lo, 1.0);
  EXPECT_GT(j["action"]["speed"].get<double>(), 1.0);
}

TEST(RobustInput, ExpressionsThatAreNaNOrNeverFeasible) {
  // sqrt of a negative number is NaN everywhere: no point is admitted, a locked decision.
  // speed > 10 never holds on [0, 3]: the same; with the fallback on there is still no point
  // that keeps the (hard) restriction.
  for (const char* p : {"sqrt(speed - 100) < 1", "speed > 10", "0 * speed > 1"}) {
    for (const char* extra : {"", R"(, "fallback": true)"}) {
      const nlohmann::json j = expect_decision(decide(where(p, extra), {512, 30}));
      EXPECT_EQ(j["agenda"], nlohmann::json::array()) << p;
      EXPECT_TRUE(j["action"].is_null()) << p;
      EXPECT_EQ(j["vetoes"][0]["removed"], 1) << p;
    }
  }
  expect_error(decide(where("speed +")), 2, "behaviors[0].restrict[0].keep.where");
  expect_error(decide(where("sped < 1")), 2, "behaviors[0].restrict[0].keep.where");
}
#endif

}  // namespace
