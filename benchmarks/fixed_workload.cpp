// The fixed-workload timing: every method decides the same recorded situations, so their costs
// compare on equal work (the experiment's own decision times are each method's own situations).
// A situation is what the agent knows at a step: its position, its current action, the target
// and the obstacle cells it perceives. They are recorded from default-config episodes of the
// paper's six methods (--per-rate decisions of each method and rate, from the first runs); then
// every method builds its behaviours from each situation and decides it --repeat times with one
// workspace, keeping the median thread CPU time.
//
//   intervote_fixed_workload [--per-rate N] [--repeat R] [--seed S] OUT.csv
//
// OUT.csv: situation, method, agenda, cpu_us (one row per situation and method), for
// benchmarks/plot_workload.py.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "intervote/experiment/seed.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/sim/behaviors.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/method.hpp"
#include "intervote/thread_clock.hpp"

namespace {

namespace iv = intervote;

struct Situation {
  iv::sim::AgentState agent;
  iv::sim::Cell target;
  std::vector<iv::sim::Cell> perceived;
  std::uint64_t seed = 0;
};

std::vector<Situation> record(const iv::sim::SimConfig& config, std::size_t per_rate,
                              std::uint64_t seed) {
  std::vector<Situation> out;
  for (const std::string& name : iv::sim::paper_method_names()) {
    const iv::sim::Method method = iv::sim::method_by_name(name);
    for (const double rate : {5.0, 10.0, 15.0, 20.0, 25.0}) {
      std::size_t kept = 0;
      for (std::size_t run = 0; kept < per_rate; ++run) {
        iv::sim::Episode e(config, method, rate,
                           {iv::experiment::world_seed(seed, rate, run),
                            iv::experiment::run_seed(seed, name, rate, run)});
        while (!e.done() && kept < per_rate) {
          const iv::sim::AgentState before = e.agent();
          const iv::sim::StepRecord rec = e.step();
          // The world the decision saw: the step's change comes first, then it stays still.
          out.push_back({before, rec.world->target(),
                         rec.world->perceive(before.position, config.perception_radius,
                                             config.edge == iv::sim::Edge::obstacle),
                         rec.decision_seed});
          ++kept;
        }
      }
    }
  }
  return out;
}

int run(int argc, char** argv) {
  CLI::App app{"Times every paper method on the same recorded grid-world situations"};
  std::size_t per_rate = 20, repeat = 5;
  std::uint64_t seed = 1;
  std::string out_path;
  app.add_option("--per-rate", per_rate, "situations recorded per method and change rate")
      ->check(CLI::Range(1, 100000));
  app.add_option("--repeat", repeat, "decisions per situation and method (the median is kept)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed, "the experiment seed the episodes are recorded with");
  app.add_option("out", out_path, "the CSV file to write")->required();
  CLI11_PARSE(app, argc, argv);

  const iv::sim::SimConfig config;
  const auto domain = std::make_shared<const iv::Domain>(iv::sim::action_domain(config));
  const std::vector<Situation> situations = record(config, per_rate, seed);
  std::ofstream out(out_path);
  out << "situation,method,agenda,cpu_us\n";
  for (const std::string& name : iv::sim::paper_method_names()) {
    const iv::sim::Method method = iv::sim::method_by_name(name);
    const iv::ActionSelector selector(domain, method.options);
    iv::Workspace workspace;
    std::vector<std::int64_t> ns(repeat);
    for (std::size_t i = 0; i < situations.size(); ++i) {
      const Situation& s = situations[i];
      const std::vector<iv::Behavior> behaviors = iv::sim::make_behaviors(
          config, method, domain, s.agent, s.target, s.perceived);
      const iv::Point current{s.agent.speed, s.agent.heading};
      std::size_t agenda = 0;
      for (std::size_t r = 0; r < repeat; ++r) {
        const std::int64_t t0 = iv::thread_cpu_ns();
        const iv::Decision d = selector.decide(behaviors, current, s.seed, workspace);
        ns[r] = iv::thread_cpu_ns() - t0;
        agenda = d.agenda.size();
      }
      std::nth_element(ns.begin(), ns.begin() + static_cast<std::ptrdiff_t>(repeat / 2), ns.end());
      out << i << ',' << name << ',' << agenda << ','
          << static_cast<double>(ns[repeat / 2]) / 1000 << '\n';
    }
  }
  if (!out) {
    std::cerr << "intervote_fixed_workload: cannot write " << out_path << '\n';
    return 1;
  }
  std::cout << situations.size() << " situations x " << iv::sim::paper_method_names().size()
            << " methods -> " << out_path << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "intervote_fixed_workload: " << e.what() << '\n';
    return 1;
  }
}
