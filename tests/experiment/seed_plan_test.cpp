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

TEST(experiment_seed, WorldSeedMatchesTheDocumentedDerivation) {
  EXPECT_EQ(world_seed(0, 5.0, 0), 0xe14bf31ae207beb2ULL);
  EXPECT_EQ(world_seed(42, 25.0, 199), 0x65b91935c8cbc3b2ULL);
  EXPECT_EQ(world_seed(~0ULL, 12.5, 7), 0xdfb7ebe7a92ffe04ULL);
  EXPECT_EQ(world_seed(2011, 10.0, 3), 0x39472cb8c411994fULL);
  EXPECT_EQ(world_seed(1, -0.0, 0), world_seed(1, 0.0, 0));
  EXPECT_NE(world_seed(7, 10, 3), world_seed(8, 10, 3));
  EXPECT_NE(world_seed(7, 10, 3), world_seed(7, 15, 3));
  EXPECT_NE(world_seed(7, 10, 3), world_seed(7, 10, 4));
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
  std::set<std::uint64_t> seeds, worlds;
  for (const Task& t : plan) {
    seeds.insert(t.seed);
    worlds.insert(t.world_seed);
  }
  EXPECT_EQ(seeds.size(), plan.size());
  EXPECT_EQ(worlds.size(), plan.size() / 6);  // one world per (rate, run)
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
  // Interleaved: run 0 at rate 5 for a, b, c; run 0 at rate 10; ...; run 3 at rate 25.
  const auto plan = make_plan(kMethods, kRates, 4, 99);
  ASSERT_EQ(plan.size(), 36u);
  EXPECT_EQ(plan[0], (Task{"a", 5, 0, run_seed(99, "a", 5, 0), world_seed(99, 5, 0)}));
  EXPECT_EQ(plan[5], (Task{"c", 10, 0, run_seed(99, "c", 10, 0), world_seed(99, 10, 0)}));
  EXPECT_EQ(plan[10], (Task{"b", 5, 1, run_seed(99, "b", 5, 1), world_seed(99, 5, 1)}));
  EXPECT_EQ(plan[35], (Task{"c", 25, 3, run_seed(99, "c", 25, 3), world_seed(99, 25, 3)}));
  // Every method of a (rate, run) gets the same world seed, and its own decisions' seed.
  for (std::size_t i = 0; i < plan.size(); i += 3) {
    EXPECT_EQ(plan[i].world_seed, plan[i + 1].world_seed);
    EXPECT_EQ(plan[i].world_seed, plan[i + 2].world_seed);
    EXPECT_NE(plan[i].seed, plan[i + 1].seed);
  }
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
  // Shard 2 of 3 holds the (rate, run) pairs 1, 4, 7, ... of the order, each with its three
  // methods: plan positions 3..5, 12..14, ...
  const auto shard = make_plan(kMethods, kRates, 7, 5, {2, 3});
  const auto full = make_plan(kMethods, kRates, 7, 5);
  ASSERT_EQ(shard.size(), 21u);
  for (std::size_t i = 0; i < shard.size(); ++i)
    EXPECT_EQ(shard[i], full[9 * (i / 3) + 3 + i % 3]);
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
