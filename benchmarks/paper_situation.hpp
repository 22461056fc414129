// The paper's agenda (docs/design.md §6) for the benchmarks: speed [0, 3], heading [0, 360);
// GoFast, TowardGoal, Inertia and one AvoidObstacle per perceived obstacle, drawn from a fixed
// seed. What each AvoidObstacle forbids is the caller's choice (a box, a polygon, a predicate),
// so every program times the same situations. Described in docs/benchmarks.md.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/alternative.hpp"
#include "intervote/pipeline/behavior.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace intervote::bench {

constexpr std::size_t kSituations = 8;
constexpr std::size_t kObstacles = 3;
constexpr std::uint64_t kSituationSeed = 2011;
constexpr double kMaxSpeed = 3.0;
constexpr double kPerception = 2.0;    // the agent perceives within radius 2
constexpr double kClearWidth = 60.0;   // width of AvoidObstacle's heading arc, degrees
constexpr double kSectorMargin = 5.0;  // degrees added on each side of an obstacle's sector

inline const std::shared_ptr<const Domain>& paper_domain() {
  static const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0.0, kMaxSpeed, false}, {"heading", 0.0, 360.0, true}});
  return d;
}

inline double wrap_degrees(double x) {
  x = std::fmod(x, 360.0);
  return x < 0.0 ? x + 360.0 : x;
}

inline double geodesic(double a, double b) {
  const double g = std::fabs(wrap_degrees(a) - wrap_degrees(b));
  return std::min(g, 360.0 - g);
}

// The arc [from, to] in user bounds (from > to wraps through the seam).
inline Interval arc(double from, double to) {
  return {wrap_degrees(from), wrap_degrees(to)};
}

inline Alternative alternative(const std::vector<std::pair<std::string, Interval>>& bounds) {
  return Alternative::from_bounds(*paper_domain(), bounds);
}

// A perceived obstacle: a unit cell at distance `near` along `bearing` (degrees), facing the
// agent. `half` is the half-width of the heading sector the paper's box forbids: the angle the
// cell covers plus kSectorMargin.
struct Obstacle {
  double bearing = 0;
  double near = 0;
  double half = 0;
};

// The paper's box restriction: forbid the obstacle's sector × speed [near, 3].
inline RestrictionPtr sector_box(const Obstacle& o) {
  return BoxRestriction::from_bounds(
      paper_domain(),
      {{"heading", arc(o.bearing - o.half, o.bearing + o.half)}, {"speed", {o.near, kMaxSpeed}}},
      BoxRestriction::Mode::forbid);
}

// What an AvoidObstacle forbids for its obstacle (nullptr: nothing).
using ObstacleRestriction = std::function<RestrictionPtr(const Obstacle&)>;

struct Situation {
  std::vector<Behavior> behaviors;
  Point current;
};

// One step. The draws are the same whether AvoidObstacle proposes one side of its obstacle (the
// side nearer the goal) or both, and whatever it forbids, so situations differ only by that.
// `obstacles` AvoidObstacle behaviours (the scaling benchmark varies it; the others use three).
inline Situation make_situation(Rng& rng, bool two_sided, const ObstacleRestriction& forbid,
                                std::size_t obstacles = kObstacles) {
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
  for (std::size_t k = 0; k < obstacles; ++k) {
    Obstacle o;
    o.bearing = rng.uniform(0.0, 360.0);
    o.near = rng.uniform(0.5, kPerception);
    o.half = std::atan2(0.5, o.near) * 180.0 / std::numbers::pi + kSectorMargin;
    const Interval left = arc(o.bearing + o.half, o.bearing + o.half + kClearWidth);
    const Interval right = arc(o.bearing - o.half - kClearWidth, o.bearing - o.half);
    const Interval speeds{0.0, speed};

    Behavior avoid{"AvoidObstacle" + std::to_string(k), {}, {}};
    if (two_sided) {
      avoid.proposals.push_back(alternative({{"speed", speeds}, {"heading", left}}));
      avoid.proposals.push_back(alternative({{"speed", speeds}, {"heading", right}}));
    } else {
      const bool go_left = geodesic(o.bearing + o.half + kClearWidth / 2, goal) <=
                           geodesic(o.bearing - o.half - kClearWidth / 2, goal);
      avoid.proposals.push_back(
          alternative({{"speed", speeds}, {"heading", go_left ? left : right}}));
    }
    if (RestrictionPtr r = forbid(o)) avoid.restrictions.push_back(std::move(r));
    s.behaviors.push_back(std::move(avoid));
  }
  return s;
}

// kSituations steps from kSituationSeed.
inline std::vector<Situation> make_situations(bool two_sided,
                                              const ObstacleRestriction& forbid = sector_box) {
  Rng rng(kSituationSeed);
  std::vector<Situation> out;
  for (std::size_t i = 0; i < kSituations; ++i)
    out.push_back(make_situation(rng, two_sided, forbid));
  return out;
}

// Mean agenda size and share of locked decisions over the situations (untimed): the counters
// `agenda` and `locked`.
inline void report_agenda(benchmark::State& state, const ActionSelector& selector,
                          const std::vector<Situation>& sits) {
  double agenda = 0.0;
  double locked = 0.0;
  for (const Situation& s : sits) {
    const Decision d = selector.decide(s.behaviors, s.current);
    agenda += static_cast<double>(d.agenda.size());
    locked += d.locked() ? 1.0 : 0.0;
  }
  state.counters["agenda"] = agenda / static_cast<double>(sits.size());
  state.counters["locked"] = locked / static_cast<double>(sits.size());
}

// The timed loop: only decide() on the situations in turn, one seed per iteration (as one per
// simulation step). The returned Decision's destruction is inside the loop: a caller pays it too.
inline void time_decisions(benchmark::State& state, const ActionSelector& selector,
                           const std::vector<Situation>& sits) {
  std::size_t i = 0;
  std::uint64_t seed = 0;
  Workspace workspace;  // as a loop of decisions on one thread keeps it
  for (auto _ : state) {
    const Situation& s = sits[i];
    Decision d = selector.decide(s.behaviors, s.current, seed++, workspace);
    benchmark::DoNotOptimize(d);
    i = i + 1 == sits.size() ? 0 : i + 1;
  }
}

}  // namespace intervote::bench
