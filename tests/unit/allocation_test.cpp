// The box path allocates nothing per decision beyond the returned Decision: on the recorded
// paper workload (benchmarks/data/paper-workload.json), for every preset, a decision frees
// nothing while it runs (no temporary), and destroying its result frees exactly what it
// allocated (every allocation is part of the result; nothing went to scratch or leaked).
// Counted by the replaced global operator new/delete of benchmarks/allocation_counter.hpp,
// per thread. The decisions share one Workspace, whose buffers grow to the largest decision
// once: the first pass over the workload warms them up.
#include <gtest/gtest.h>

#include <string>

#include "../../benchmarks/allocation_counter.hpp"
#include "../../benchmarks/workload.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/options.hpp"

namespace iv = intervote;
using iv::bench::t_allocations;
using iv::bench::t_deallocations;

namespace {

const iv::bench::Workload& workload() {
  static const iv::bench::Workload w = iv::bench::read_workload(INTERVOTE_WORKLOAD_FILE);
  return w;
}

class BoxPath : public ::testing::TestWithParam<std::string> {};

TEST_P(BoxPath, AllocatesOnlyTheResult) {
  const std::string method = GetParam();
  const iv::ActionSelector selector(workload().domain, iv::preset(method));
  const auto& decisions = workload().methods.at(method);
  ASSERT_GE(decisions.size(), 100u);
  iv::Workspace workspace;
  for (const auto& r : decisions)  // warm-up
    (void)selector.decide(r.behaviors, r.current, r.seed, workspace);

  std::size_t allocating = 0;
  for (const auto& r : decisions) {
    const std::uint64_t a0 = t_allocations, f0 = t_deallocations;
    auto* d = new iv::Decision(selector.decide(r.behaviors, r.current, r.seed, workspace));
    const std::uint64_t allocated = t_allocations - a0 - 1;  // less the `new` above
    const std::uint64_t freed_during = t_deallocations - f0;
    const std::uint64_t f1 = t_deallocations;
    delete d;
    const std::uint64_t freed_with_result = t_deallocations - f1 - 1;
    const std::string where = method + " rate " + std::to_string(r.rate) + " run " +
                              std::to_string(r.run) + " step " + std::to_string(r.step);
    ASSERT_EQ(freed_during, 0u) << where << ": temporaries freed during the decision";
    ASSERT_EQ(freed_with_result, allocated) << where << ": allocations not owned by the result";
    allocating += allocated > 0;
  }
  EXPECT_GT(allocating, 0u);  // the counter sees the result's allocations at all
}

INSTANTIATE_TEST_SUITE_P(Presets, BoxPath,
                         ::testing::Values("no-indiff-1", "no-indiff-2", "product", "median-before",
                                           "median-after", "one-of-result"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
