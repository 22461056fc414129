#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "intervote/error.hpp"
#include "intervote/experiment/plan.hpp"
#include "intervote/experiment/seed.hpp"

using namespace intervote;
using namespace intervote::experiment;

// Expected values computed independently by a Python transcription of the mixing documented in
// seed.hpp (tests/experiment/seed_reference.py: arbitrary-precision integers masked to 64 bits).
TEST(experiment_seed, MatchesTheDocumentedDerivation) {
  EXPECT_EQ(run_seed(0, "no-indiff-1", 5.0, 0), 0x3c33b82adcb42032ULL);
  EXPECT_EQ(run_seed(42, "median-after", 25.0, 199), 0x12d90a973e31a81aULL);
  EXPECT_EQ(run_seed(~0ULL, "one-of-result", 12.5, 7), 0xd1b9b9d7c950b1dcULL);
  EXPECT_EQ(run_seed(1, "", 0.0, 0), 0xb40e38da32ad3c8dULL);
  EXPECT_EQ(run_seed(2011, "product", 10.0, 3), 0xa993db157dfd4787ULL);
}

TEST(experiment_seed, StringHashIsFnv1a64) {
  EXPECT_EQ(stable_hash(""), 0xcbf29ce484222325ULL);   // the FNV offset basis
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cULL);  // published FNV-1a test vector
  EXPECT_EQ(stable_hash("median-after"), 0x66414063e9409ee4ULL);
}

TEST(experiment_seed, NegativeZeroRateIsZero) {
  EXPECT_EQ(run_seed(1, "", -0.0, 0), run_seed(1, "", 0.0, 0));
}

TEST(experiment_seed, EveryInputMatters) {
  const std::uint64_t base = run_seed(7, "median-after", 10, 3);
  EXPECT_NE(base, run_seed(8, "median-after", 10, 3));
  EXPECT_NE(base, run_seed(7, "median-before", 10, 3));
  EXPECT_NE(base, run_seed(7, "median-after", 15, 3));
  EXPECT_NE(base, run_seed(7, "median-after", 10, 4));
}

TEST(experiment_seed, DistinctOverAFullPlan) {
  const auto plan = make_plan(
      {"no-indiff-1", "no-indiff-2", "product", "median-before", "median-after", "one-of-result"},
      {5, 10, 15, 20, 25}, 200, 2011);
  std::set<std::uint64_t> seeds;
  for (const Task& t : plan)
    seeds.insert(t.seed);
  EXPECT_EQ(seeds.size(), plan.size());
}

namespace {
const std::vector<std::string> kMethods{"a", "b", "c"};
const std::vector<double> kRates{5, 10, 25};

using Key = std::tuple<std::string, double, std::size_t>;
Key key(const Task& t) {
  return {t.method, t.rate, t.run};
}
}  // namespace

TEST(experiment_plan, FixedOrderAndSeeds) {
  const auto plan = make_plan(kMethods, kRates, 4, 99);
  ASSERT_EQ(plan.size(), 36u);
  EXPECT_EQ(plan[0], (Task{"a", 5, 0, run_seed(99, "a", 5, 0)}));
  EXPECT_EQ(plan[5], (Task{"a", 10, 1, run_seed(99, "a", 10, 1)}));
  EXPECT_EQ(plan[35], (Task{"c", 25, 3, run_seed(99, "c", 25, 3)}));
}

TEST(experiment_plan, ShardsAreDisjointAndCoverThePlan) {
  const auto full = make_plan(kMethods, kRates, 7, 5);
  for (std::size_t n : {1u, 2u, 3u, 5u, 10u, 63u, 64u, 100u}) {
    std::vector<Task> joined;
    std::set<Key> seen;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto shard = make_plan(kMethods, kRates, 7, 5, {k, n});
      for (const Task& t : shard) {
        EXPECT_TRUE(seen.insert(key(t)).second) << "task in two shards, N = " << n;
        joined.push_back(t);
      }
    }
    ASSERT_EQ(joined.size(), full.size()) << "N = " << n;
    for (const Task& t : full)
      EXPECT_NE(std::find(joined.begin(), joined.end(), t), joined.end()) << "N = " << n;
  }
}

TEST(experiment_plan, ShardIsStable) {
  EXPECT_EQ(make_plan(kMethods, kRates, 7, 5, {2, 3}), make_plan(kMethods, kRates, 7, 5, {2, 3}));
  const auto shard = make_plan(kMethods, kRates, 7, 5, {2, 3});
  const auto full = make_plan(kMethods, kRates, 7, 5);
  ASSERT_EQ(shard.size(), 21u);
  for (std::size_t i = 0; i < shard.size(); ++i)
    EXPECT_EQ(shard[i], full[3 * i + 1]);
}

TEST(experiment_plan, ParsesShards) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 8u);
  for (const char* bad : {"", "3", "0/2", "3/2", "1/0", "a/b", "1/2/3", "-1/2", "1 /2", "1/2x"})
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  try {
    parse_shard("4/3");
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "shard");
  }
}

TEST(experiment_plan, RejectsBadInput) {
  EXPECT_THROW(make_plan({}, kRates, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, {}, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, kRates, 0, 0), InputError);
  EXPECT_THROW(make_plan({"a", "a"}, kRates, 1, 0), InputError);
  EXPECT_THROW(make_plan({""}, kRates, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, {5, 5}, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, {-1}, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, {101}, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, {std::nan("")}, 1, 0), InputError);
  EXPECT_THROW(make_plan(kMethods, kRates, 1, 0, {0, 1}), InputError);
  EXPECT_THROW(make_plan(kMethods, kRates, 1, 0, {3, 2}), InputError);
}
