#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace intervote::experiment {

// One run to compute: the key (method, rate, run) and the seeds derived from it (seed.hpp): the
// decisions' from the whole key, the world's from (rate, run) alone.
struct Task {
  std::string method;
  double rate = 0;  // percent of the obstacles that move each step
  std::size_t run = 0;
  std::uint64_t seed = 0;
  std::uint64_t world_seed = 0;

  bool operator==(const Task&) const = default;
};

// Shard `index` of `count` (1-based, "K/N" on the command line).
struct Shard {
  std::size_t index = 1;
  std::size_t count = 1;
};

// Parses "K/N" with 1 <= K <= N; InputError("shard", ...) otherwise.
Shard parse_shard(std::string_view text);

// The tasks methods x rates x runs, interleaved: run by run, rate by rate, every method in turn
// (the methods of one (rate, run) are neighbours, so drift in the machine's load over the plan
// falls on every method alike), restricted to a shard: the (rate, run) at position g of that
// order belongs to shard (g mod N) + 1 with all its methods. So shards are disjoint, their
// union is the unsharded plan, each shard holds whole pairs, and each has an even mix of
// methods (their costs differ a lot). Throws InputError for an empty or duplicated method or
// rate, a rate outside [0, 100] or not finite, runs == 0, or a bad shard.
std::vector<Task> make_plan(const std::vector<std::string>& methods,
                            const std::vector<double>& rates, std::size_t runs,
                            std::uint64_t experiment_seed, Shard shard = {});

}  // namespace intervote::experiment
