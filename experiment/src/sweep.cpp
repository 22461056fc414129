#include "intervote/experiment/sweep.hpp"

#include "intervote/experiment/summary.hpp"
#include "intervote/experiment/trace.hpp"
#include "intervote/sim/episode.hpp"

namespace intervote::experiment {

SweepReport run_sweep(experiment::Store& store, const ExperimentSetup& setup,
                      const std::vector<std::vector<experiment::Task>>& plans,
                      const experiment::RunnerOptions& options) {
  SweepReport report;
  for (std::size_t w = 0; w < setup.worlds.size(); ++w) {
    const World& world = setup.worlds[w];
    const std::int64_t id = store.open_experiment(world.parameters, setup.seed);
    const auto episode = [&](const experiment::Task& t, experiment::Trace* trace) {
      const sim::StepObserver observe = trace != nullptr ? experiment::trace_into(*trace) : nullptr;
      return sim::run_episode(world.config, setup.method(t.method), t.rate, t.run,
                              sim::RunSeeds{t.world_seed, t.seed},
                              trace != nullptr ? &observe : nullptr);
    };
    try {
      const experiment::RunReport r =
          experiment::run_experiment(store, id, plans[w], episode, options);
      report.computed += r.computed;
      report.already_stored += r.already_stored;
    } catch (const experiment::EpisodeError& e) {
      if (world.name.empty()) throw;
      throw experiment::EpisodeError(e.task(), e.cause(),
                                     "world \"" + world.name + "\": " + e.what());
    }
  }
  return report;
}

std::string sweep_summary(const experiment::Store& store, const ExperimentSetup& setup) {
  std::string out;
  for (const World& world : setup.worlds) {
    const auto id = store.find_experiment(world.parameters, setup.seed);
    if (!world.name.empty()) {
      if (!out.empty()) out += '\n';
      out += "world " + world.name + '\n';
    }
    out += experiment::format_summary(id ? experiment::summarize(store, *id, setup.chosen)
                                         : std::vector<experiment::SummaryRow>{});
  }
  return out;
}

}  // namespace intervote::experiment
