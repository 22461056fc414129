// The recorded paper workload (workload.hpp), replayed: one ActionSelector::decide per recorded
// decision, per method; the bare measure matrix of the same decisions; and the stages of a
// decision one at a time. What is measured and the figures: docs/benchmarks.md.
//
//   intervote_bench_workload [--workload FILE] [Google Benchmark flags]
// (default FILE: the benchmarks/data/paper-workload.json of the source tree this was built from)

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/decision_stages.hpp"
#include "intervote/pipeline/options.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/random.hpp"
#include "intervote/select/point_selector.hpp"
#include "intervote/vote/measure.hpp"
#include "intervote/vote/voting_rule.hpp"
#include "measure_matrix.hpp"
#include "workload.hpp"

namespace {

namespace iv = intervote;
using iv::bench::AllocationCount;
using iv::bench::RecordedDecision;

const iv::bench::Workload* g_workload = nullptr;

const std::vector<RecordedDecision>& decisions(const std::string& method) {
  return g_workload->methods.at(method);
}

// The replay must be the recorded decision, bit for bit: else the figure is not the workload's.
bool replays(const iv::ActionSelector& selector, const std::vector<RecordedDecision>& ds,
             std::string& why) {
  iv::Workspace workspace;
  for (const RecordedDecision& r : ds) {
    const iv::Decision d = selector.decide(r.behaviors, r.current, r.seed, workspace);
    if (d.agenda.size() != r.agenda || d.action != r.action) {
      why = "rate " + std::to_string(r.rate) + " run " + std::to_string(r.run) + " step " +
            std::to_string(r.step) + " does not replay as recorded";
      return false;
    }
  }
  return true;
}

void bm_decide(benchmark::State& state, const std::string& method) {
  const iv::ActionSelector selector(g_workload->domain, iv::preset(method));
  const std::vector<RecordedDecision>& ds = decisions(method);
  std::string why;
  if (!replays(selector, ds, why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  double agenda = 0;
  for (const RecordedDecision& r : ds)
    agenda += static_cast<double>(r.agenda);
  state.counters["agenda"] = agenda / static_cast<double>(ds.size());
  std::size_t i = 0;
  iv::Workspace workspace;  // as a loop of decisions on one thread keeps it
  const AllocationCount allocations;
  for (auto _ : state) {
    const RecordedDecision& r = ds[i];
    iv::Decision d = selector.decide(r.behaviors, r.current, r.seed, workspace);
    benchmark::DoNotOptimize(d);
    i = i + 1 == ds.size() ? 0 : i + 1;
  }
  allocations.report(state);
}

// preference_measure for every behaviour × every agenda hull of the same decisions (the hulls
// and the behaviours' preferred proposals prepared outside the loop): the work no method skips.
void bm_measure_matrix(benchmark::State& state, const std::string& method) {
  const iv::ActionSelector selector(g_workload->domain, iv::preset(method));
  std::vector<iv::bench::MatrixInput> work;
  for (const RecordedDecision& r : decisions(method))
    work.push_back(iv::bench::matrix_input(selector, r.behaviors, r.current, r.seed));
  iv::bench::time_measure_matrix(state, selector, work);
}

// ---- The stages of decide (decision_stages.hpp) one at a time: each timed on the results of
// the earlier ones for the same decisions, computed once outside the loop.
enum class Stage { propose, restrict, summarise, elicit, aggregate, select };
constexpr const char* kStageNames[] = {"propose", "restrict",  "summarise",
                                       "elicit",  "aggregate", "select"};

void bm_stage(benchmark::State& state, const std::string& method, Stage stage) {
  const iv::Options o = iv::preset(method);
  const std::shared_ptr<const iv::Domain>& domain = g_workload->domain;
  const iv::Domain& dom = *domain;
  const auto& rule = o.vote.rule;
  const auto& selector = o.select.method;
  struct Work {
    const RecordedDecision* r = nullptr;
    iv::Proposals proposed;
    iv::Restricted restricted;
    std::vector<iv::Veto> vetoes;
    std::vector<iv::AgendaItem> agenda;
    std::vector<std::vector<double>> measures;
    std::vector<iv::Ballot> ballots;
    iv::CloneVote vote;
  };
  iv::SummaryBuffers summary;
  std::vector<std::size_t> group_of;
  std::vector<Work> work;
  for (const RecordedDecision& r : decisions(method)) {
    Work w;
    w.r = &r;
    w.proposed = iv::propose(dom, r.behaviors, o.alternatives, o.indifference, r.current);
    iv::restrict_candidates(domain, w.proposed.candidates, r.behaviors, o.agenda_cap, w.restricted,
                            w.vetoes);
    w.agenda = iv::summarise(domain, o, w.proposed, w.restricted, r.behaviors, r.current, summary);
    iv::elicit(dom, o.preference, w.proposed, w.agenda, w.measures, w.ballots);
    iv::Rng rng(r.seed);
    w.vote = iv::aggregate(*rule, o.vote, w.agenda, r.behaviors.size(), w.ballots, w.measures,
                           group_of, rng);
    if (stage == Stage::select && !w.vote.winner) continue;  // a locked decision selects nothing
    work.push_back(std::move(w));
  }
  if (work.empty()) {
    state.SkipWithError("no recorded decision reaches this stage");
    return;
  }
  iv::Proposals proposals;
  iv::ProposalBuffers buffers;
  std::size_t i = 0;
  const AllocationCount allocations;
  for (auto _ : state) {
    Work& w = work[i];
    const RecordedDecision& r = *w.r;
    switch (stage) {
      case Stage::propose:
        // Into reused buffers, as decide does.
        iv::propose_into(dom, r.behaviors, o.alternatives, o.indifference, r.current, o.agenda_cap,
                         proposals, buffers);
        benchmark::DoNotOptimize(proposals.candidates.data());
        break;
      case Stage::restrict:
        iv::restrict_candidates(domain, w.proposed.candidates, r.behaviors, o.agenda_cap,
                                w.restricted, w.vetoes);
        benchmark::DoNotOptimize(w.restricted.candidates.data());
        break;
      case Stage::summarise: {
        std::vector<iv::AgendaItem> agenda =
            iv::summarise(domain, o, w.proposed, w.restricted, r.behaviors, r.current, summary);
        benchmark::DoNotOptimize(agenda);
        break;
      }
      case Stage::elicit:
        iv::elicit(dom, o.preference, w.proposed, w.agenda, w.measures, w.ballots);
        benchmark::DoNotOptimize(w.ballots.data());
        break;
      case Stage::aggregate: {
        iv::Rng rng(r.seed);
        iv::CloneVote v = iv::aggregate(*rule, o.vote, w.agenda, r.behaviors.size(), w.ballots,
                                        w.measures, group_of, rng);
        benchmark::DoNotOptimize(v);
        break;
      }
      case Stage::select: {
        iv::Rng rng(r.seed);
        std::size_t winner = *w.vote.winner;
        const iv::Selection selection{*selector,   *rule,     o.vote.tiebreak, w.proposed,
                                      r.behaviors, r.current, o.preference};
        std::optional<iv::Point> a =
            iv::select_action(selection, w.agenda, w.vote.scores, winner, rng);
        benchmark::DoNotOptimize(a);
        break;
      }
    }
    benchmark::ClobberMemory();
    i = i + 1 == work.size() ? 0 : i + 1;
  }
  allocations.report(state);
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  std::string path = INTERVOTE_WORKLOAD_FILE;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--workload") == 0 && i + 1 < argc) {
      path = argv[++i];
      continue;
    }
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  static iv::bench::Workload workload;
  try {
    workload = iv::bench::read_workload(path);
  } catch (const std::exception& e) {
    std::cerr << "intervote_bench_workload: " << path << ": " << e.what() << '\n';
    return 2;
  }
  g_workload = &workload;
  for (const std::string_view name : iv::preset_names()) {
    const std::string method(name);
    benchmark::RegisterBenchmark(("decide/" + method).c_str(),
                                 [method](benchmark::State& s) { bm_decide(s, method); });
    benchmark::RegisterBenchmark(("measure-matrix/" + method).c_str(),
                                 [method](benchmark::State& s) { bm_measure_matrix(s, method); });
  }
  for (const std::string_view name : iv::preset_names())
    for (int k = 0; k < 6; ++k) {
      const std::string method(name);
      const auto stage = static_cast<Stage>(k);
      benchmark::RegisterBenchmark(
          ("stage/" + method + "/" + kStageNames[k]).c_str(),
          [method, stage](benchmark::State& s) { bm_stage(s, method, stage); });
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "intervote_bench_workload: " << e.what() << '\n';
    return 1;
  }
}
