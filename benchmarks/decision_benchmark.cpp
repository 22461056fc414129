// One ActionSelector::decide on the paper's agenda (DESIGN §5, §6), per method, and the bare
// measure matrix every method has to compute. What is measured and the figures:
// docs/benchmarks.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "intervote/action_selector.hpp"
#include "intervote/alternative.hpp"
#include "intervote/behavior.hpp"
#include "intervote/box_restriction.hpp"
#include "intervote/measure.hpp"
#include "intervote/options.hpp"
#include "intervote/propose.hpp"
#include "intervote/random.hpp"

// ---- Heap allocations, counted by replacing the global operator new/delete of this program.
// Over-aligned allocations (align_val_t) keep the library's operators and are not counted;
// intervote makes none.
namespace {

// Per thread, so no atomics: a lock-prefixed add per allocation would cost several ns, a
// noticeable share of a decision that allocates some 300-500 times. The benchmarks run on one
// thread.
thread_local std::uint64_t t_allocations = 0;
thread_local std::uint64_t t_bytes = 0;

void* counted_alloc(std::size_t n) {
  ++t_allocations;
  t_bytes += n;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

void* counted_alloc_nothrow(std::size_t n) noexcept {
  ++t_allocations;
  t_bytes += n;
  return std::malloc(n == 0 ? 1 : n);
}

}  // namespace

void* operator new(std::size_t n) {
  return counted_alloc(n);
}
void* operator new[](std::size_t n) {
  return counted_alloc(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return counted_alloc_nothrow(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return counted_alloc_nothrow(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace {

namespace iv = intervote;
using iv::Interval;

// ---- The paper's agenda (§4): speed [0, 3], heading [0, 360); GoFast, TowardGoal, Inertia and
// one AvoidObstacle per perceived obstacle.
constexpr std::size_t kSituations = 8;
constexpr std::size_t kObstacles = 3;
constexpr std::uint64_t kSituationSeed = 2011;
constexpr double kMaxSpeed = 3.0;
constexpr double kPerception = 2.0;   // the agent perceives within radius 2
constexpr double kClearWidth = 60.0;  // width of AvoidObstacle's heading arc, degrees

struct Situation {
  std::vector<iv::Behavior> behaviors;
  iv::Point current;
};

const std::shared_ptr<const iv::Domain>& paper_domain() {
  static const auto d = std::make_shared<const iv::Domain>(
      std::vector<iv::Component>{{"speed", 0.0, kMaxSpeed, false}, {"heading", 0.0, 360.0, true}});
  return d;
}

double wrap_degrees(double x) {
  x = std::fmod(x, 360.0);
  return x < 0.0 ? x + 360.0 : x;
}

double geodesic(double a, double b) {
  const double g = std::fabs(wrap_degrees(a) - wrap_degrees(b));
  return std::min(g, 360.0 - g);
}

// The arc [from, to] in user bounds (from > to wraps through the seam).
Interval arc(double from, double to) {
  return {wrap_degrees(from), wrap_degrees(to)};
}

iv::Alternative alternative(const std::vector<std::pair<std::string, Interval>>& bounds) {
  return iv::Alternative::from_bounds(*paper_domain(), bounds);
}

// The same draws whether AvoidObstacle proposes one side of its obstacle or both, so the
// no-indiff-2 situations differ from the others only by the extra alternatives.
Situation make_situation(iv::Rng& rng, bool two_sided) {
  const double speed = rng.uniform(0.5, 2.5);
  const double heading = rng.uniform(0.0, 360.0);
  const double goal = rng.uniform(0.0, 360.0);

  Situation s;
  s.current = {speed, heading};
  s.behaviors.push_back({"GoFast", {alternative({{"speed", {1.0, kMaxSpeed}}})}, {}});
  s.behaviors.push_back(
      {"TowardGoal",
       {alternative({{"speed", {speed, speed}}, {"heading", arc(goal - 10.0, goal + 10.0)}})},
       {}});
  s.behaviors.push_back(
      {"Inertia",
       {alternative({{"speed", {std::max(0.0, speed - 0.1), std::min(kMaxSpeed, speed + 0.1)}},
                     {"heading", arc(heading - 5.0, heading + 5.0)}})},
       {}});
  for (std::size_t k = 0; k < kObstacles; ++k) {
    const double bearing = rng.uniform(0.0, 360.0);
    const double near = rng.uniform(0.5, kPerception);
    // The sector a unit cell at that distance covers, with a 5 degree margin.
    const double half = std::atan2(0.5, near) * 180.0 / std::numbers::pi + 5.0;
    const Interval left = arc(bearing + half, bearing + half + kClearWidth);
    const Interval right = arc(bearing - half - kClearWidth, bearing - half);
    const Interval speeds{0.0, speed};

    iv::Behavior avoid{"AvoidObstacle" + std::to_string(k), {}, {}};
    if (two_sided) {
      avoid.proposals.push_back(alternative({{"speed", speeds}, {"heading", left}}));
      avoid.proposals.push_back(alternative({{"speed", speeds}, {"heading", right}}));
    } else {
      // One alternative: the side nearer the goal.
      const bool go_left = geodesic(bearing + half + kClearWidth / 2, goal) <=
                           geodesic(bearing - half - kClearWidth / 2, goal);
      avoid.proposals.push_back(
          alternative({{"speed", speeds}, {"heading", go_left ? left : right}}));
    }
    // Forbid the moves that reach the obstacle: its sector, from its near distance up.
    avoid.restrictions.push_back(iv::BoxRestriction::from_bounds(
        paper_domain(),
        {{"heading", arc(bearing - half, bearing + half)}, {"speed", {near, kMaxSpeed}}},
        iv::BoxRestriction::Mode::forbid));
    s.behaviors.push_back(std::move(avoid));
  }
  return s;
}

std::vector<Situation> make_situations(bool two_sided) {
  iv::Rng rng(kSituationSeed);
  std::vector<Situation> out;
  for (std::size_t i = 0; i < kSituations; ++i)
    out.push_back(make_situation(rng, two_sided));
  return out;
}

// Built once, before any timing.
const std::vector<Situation>& situations(bool two_sided) {
  static const std::vector<Situation> one = make_situations(false);
  static const std::vector<Situation> two = make_situations(true);
  return two_sided ? two : one;
}

iv::Options method_options(const std::string& method, iv::SplitPolicy split) {
  iv::Options o = iv::preset(method);  // tie-break as the preset says
  o.split = split;
  return o;
}

// Average agenda size and share of locked decisions over the situations (untimed).
void report_agenda(benchmark::State& state, const iv::ActionSelector& selector,
                   const std::vector<Situation>& sits) {
  double agenda = 0.0;
  double locked = 0.0;
  for (const Situation& s : sits) {
    const iv::Decision d = selector.decide(s.behaviors, s.current);
    agenda += static_cast<double>(d.agenda.size());
    locked += d.locked() ? 1.0 : 0.0;
  }
  state.counters["agenda"] = agenda / static_cast<double>(sits.size());
  state.counters["locked"] = locked / static_cast<double>(sits.size());
}

void report_allocations(benchmark::State& state, std::uint64_t allocations, std::uint64_t bytes) {
  state.counters["allocs"] =
      benchmark::Counter(static_cast<double>(allocations), benchmark::Counter::kAvgIterations);
  state.counters["bytes"] =
      benchmark::Counter(static_cast<double>(bytes), benchmark::Counter::kAvgIterations);
}

// ---- One decision: only decide() is in the loop; one seed per iteration, as one per step.
void bm_decide(benchmark::State& state, const std::string& method, iv::SplitPolicy split) {
  const iv::ActionSelector selector(paper_domain(), method_options(method, split));
  const std::vector<Situation>& sits = situations(method == "no-indiff-2");
  report_agenda(state, selector, sits);

  std::size_t i = 0;
  std::uint64_t seed = 0;
  const std::uint64_t allocations = t_allocations;
  const std::uint64_t bytes = t_bytes;
  for (auto _ : state) {
    const Situation& s = sits[i];
    iv::Decision d = selector.decide(s.behaviors, s.current, seed++);
    benchmark::DoNotOptimize(d);
    i = i + 1 == sits.size() ? 0 : i + 1;
  }
  report_allocations(state, t_allocations - allocations, t_bytes - bytes);
}

// ---- The bare measure matrix of the same decisions: preference_measure for every behaviour ×
// every agenda hull, the work no method can skip.
void bm_measure_matrix(benchmark::State& state, const std::string& method, iv::SplitPolicy split) {
  const iv::Options o = method_options(method, split);
  const iv::Domain& dom = *paper_domain();
  const iv::ActionSelector selector(paper_domain(), o);
  const std::vector<Situation>& sits = situations(method == "no-indiff-2");

  struct Work {
    std::vector<std::vector<iv::Alternative>> preferred;
    std::vector<iv::Box> hulls;
  };
  std::vector<Work> work;
  std::size_t most = 0;
  double entries = 0.0;
  for (const Situation& s : sits) {
    Work w;
    w.preferred =
        iv::propose(dom, s.behaviors, o.alternatives, o.indifference, s.current).preferred;
    for (const iv::AgendaItem& item : selector.decide(s.behaviors, s.current).agenda)
      w.hulls.push_back(item.hull);
    const std::size_t n = w.preferred.size() * w.hulls.size();
    most = std::max(most, n);
    entries += static_cast<double>(n);
    work.push_back(std::move(w));
  }
  state.counters["measures"] = entries / static_cast<double>(sits.size());
  std::vector<double> out(most);

  std::size_t i = 0;
  const std::uint64_t allocations = t_allocations;
  const std::uint64_t bytes = t_bytes;
  for (auto _ : state) {
    const Work& w = work[i];
    std::size_t k = 0;
    for (const std::vector<iv::Alternative>& proposals : w.preferred)
      for (const iv::Box& hull : w.hulls)
        out[k++] = iv::preference_measure(dom, o.preference, proposals, hull);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = i + 1 == work.size() ? 0 : i + 1;
  }
  report_allocations(state, t_allocations - allocations, t_bytes - bytes);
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
