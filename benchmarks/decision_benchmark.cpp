// One ActionSelector::decide on the paper's agenda (docs/design.md §5, §6), per method, and the
// bare measure matrix every method has to compute. What is measured and the figures:
// docs/benchmarks.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/options.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/vote/measure.hpp"
#include "measure_matrix.hpp"
#include "paper_situation.hpp"

namespace {

namespace iv = intervote;
using iv::bench::AllocationCount;
using iv::bench::paper_domain;
using iv::bench::Situation;

// Built once, before any timing.
const std::vector<Situation>& situations(bool two_sided) {
  static const std::vector<Situation> one = iv::bench::make_situations(false);
  static const std::vector<Situation> two = iv::bench::make_situations(true);
  return two_sided ? two : one;
}

iv::Options method_options(const std::string& method, iv::SplitPolicy split) {
  iv::Options o = iv::preset(method);  // tie-break as the preset says
  o.split = split;
  return o;
}

// ---- One decision: only decide() is in the loop; one seed per iteration, as one per step.
void bm_decide(benchmark::State& state, const std::string& method, iv::SplitPolicy split) {
  const iv::ActionSelector selector(paper_domain(), method_options(method, split));
  const std::vector<Situation>& sits = situations(method == "no-indiff-2");
  iv::bench::report_agenda(state, selector, sits);
  const AllocationCount allocations;
  iv::bench::time_decisions(state, selector, sits);
  allocations.report(state);
}

// ---- The bare measure matrix of the same decisions: preference_measure for every behaviour ×
// every agenda hull, the work no method can skip.
void bm_measure_matrix(benchmark::State& state, const std::string& method, iv::SplitPolicy split) {
  const iv::ActionSelector selector(paper_domain(), method_options(method, split));
  std::vector<iv::bench::MatrixInput> work;
  for (const Situation& s : situations(method == "no-indiff-2"))
    work.push_back(
        iv::bench::matrix_input(selector, s.behaviors, s.current, selector.options().vote.seed));
  iv::bench::time_measure_matrix(state, selector, work);
}

[[maybe_unused]] const bool kRegistered = [] {
  for (std::string_view name : iv::preset_names()) {
    const std::string method(name);
    benchmark::RegisterBenchmark(("decide/" + method).c_str(), [method](benchmark::State& state) {
      bm_decide(state, method, iv::SplitPolicy::pieces);
    });
  }
  for (std::string_view name : iv::preset_names()) {
    const std::string method(name);
    benchmark::RegisterBenchmark(("measure-matrix/" + method).c_str(),
                                 [method](benchmark::State& state) {
                                   bm_measure_matrix(state, method, iv::SplitPolicy::pieces);
                                 });
  }
  // one-of-result under two other split policies, each with its own measure matrix.
  for (iv::SplitPolicy split : {iv::SplitPolicy::whole, iv::SplitPolicy::boxes}) {
    const std::string method = "one-of-result";
    const std::string suffix = method + "/split:" + std::string(iv::to_string(split));
    benchmark::RegisterBenchmark(
        ("decide/" + suffix).c_str(),
        [method, split](benchmark::State& state) { bm_decide(state, method, split); });
    benchmark::RegisterBenchmark(
        ("measure-matrix/" + suffix).c_str(),
        [method, split](benchmark::State& state) { bm_measure_matrix(state, method, split); });
  }
  return true;
}();

}  // namespace
