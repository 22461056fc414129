#include "intervote/experiment/plan.hpp"

#include <charconv>
#include <cmath>
#include <set>

#include "intervote/error.hpp"
#include "intervote/experiment/seed.hpp"

namespace intervote::experiment {

namespace {
std::size_t parse_count(std::string_view text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw InputError(
        "shard", "expected K/N with whole numbers 1 <= K <= N, got \"" + std::string(text) + "\"");
  return value;
}

void check_shard(Shard shard) {
  if (shard.count == 0 || shard.index == 0 || shard.index > shard.count)
    throw InputError("shard", "expected 1 <= K <= N, got " + std::to_string(shard.index) + "/" +
                                  std::to_string(shard.count));
}
}  // namespace

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos)
    throw InputError("shard", "expected K/N, got \"" + std::string(text) + "\"");
  const Shard shard{parse_count(text.substr(0, slash)), parse_count(text.substr(slash + 1))};
  check_shard(shard);
  return shard;
}

std::vector<Task> make_plan(const std::vector<std::string>& methods,
                            const std::vector<double>& rates, std::size_t runs,
                            std::uint64_t experiment_seed, Shard shard) {
  check_shard(shard);
  if (methods.empty()) throw InputError("methods", "no method given");
  if (rates.empty()) throw InputError("rates", "no change rate given");
  if (runs == 0) throw InputError("runs", "must be at least 1");
  std::set<std::string> seen_methods;
  for (const std::string& m : methods) {
    if (m.empty()) throw InputError("methods", "empty method name");
    if (!seen_methods.insert(m).second)
      throw InputError("methods", "duplicate method \"" + m + "\"");
  }
  std::set<double> seen_rates;
  for (double r : rates) {
    if (!std::isfinite(r) || r < 0 || r > 100)
      throw InputError("rates",
                       "a change rate is a percentage in [0, 100], got " + std::to_string(r));
    if (!seen_rates.insert(r + 0.0).second)
      throw InputError("rates", "duplicate change rate " + std::to_string(r));
  }

  std::vector<Task> tasks;
  std::size_t position = 0;
  for (std::size_t run = 0; run < runs; ++run)
    for (double r : rates) {
      if (position++ % shard.count != shard.index - 1) continue;
      const std::uint64_t world = world_seed(experiment_seed, r, run);
      for (const std::string& m : methods)
        tasks.push_back({m, r + 0.0, run, run_seed(experiment_seed, m, r, run), world});
    }
  return tasks;
}

}  // namespace intervote::experiment
