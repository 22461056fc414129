// The bare measure matrix of a set of decisions (docs/benchmarks.md): preference_measure for
// every behaviour × every agenda hull, the work no method can skip. Its inputs (the behaviours'
// preferred proposals, as `propose` gives them under the method, and the agenda's hulls) are
// prepared outside the timed loop.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "allocation_counter.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/vote/measure.hpp"

namespace intervote::bench {

struct MatrixInput {
  std::vector<std::vector<Alternative>> preferred;
  std::vector<Box> hulls;
};

inline MatrixInput matrix_input(const ActionSelector& selector,
                                const std::vector<Behavior>& behaviors,
                                const std::optional<Point>& current, std::uint64_t seed) {
  const Options& o = selector.options();
  MatrixInput w;
  w.preferred =
      propose(selector.domain(), behaviors, o.alternatives, o.indifference, current).preferred;
  for (const AgendaItem& item : selector.decide(behaviors, current, seed).agenda)
    w.hulls.push_back(item.hull);
  return w;
}

// The timed loop over the inputs in turn; counters `measures` (mean per matrix) and the
// allocation counters.
inline void time_measure_matrix(benchmark::State& state, const ActionSelector& selector,
                                const std::vector<MatrixInput>& work) {
  const Domain& dom = selector.domain();
  const PreferenceOptions& pref = selector.options().preference;
  std::size_t most = 0;
  double entries = 0;
  for (const MatrixInput& w : work) {
    const std::size_t n = w.preferred.size() * w.hulls.size();
    most = std::max(most, n);
    entries += static_cast<double>(n);
  }
  state.counters["measures"] = entries / static_cast<double>(work.size());
  std::vector<double> out(most);
  std::size_t i = 0;
  const AllocationCount allocations;
  for (auto _ : state) {
    const MatrixInput& w = work[i];
    std::size_t k = 0;
    for (const std::vector<Alternative>& proposals : w.preferred)
      for (const Box& hull : w.hulls)
        out[k++] = preference_measure(dom, pref, proposals, hull);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = i + 1 == work.size() ? 0 : i + 1;
  }
  allocations.report(state);
}

}  // namespace intervote::bench
