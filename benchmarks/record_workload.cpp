// Records the paper workload (workload.hpp): runs the default experiment's episodes (the
// paper's six methods, its five change rates, the experiment's run seeds) and keeps the inputs
// of the first `--per-rate` decisions of each (method, rate), in run and step order.
//
//   intervote_record_workload [--per-rate N] [--seed S] OUT.json

#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "intervote/experiment/seed.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/method.hpp"
#include "intervote/version.hpp"
#include "workload.hpp"

namespace {

int record(int argc, char** argv) {
  namespace iv = intervote;
  CLI::App app{"Records the decision inputs of the default experiment for the benchmarks"};
  std::size_t per_rate = 100;
  std::uint64_t seed = 1;
  std::string out_path;
  app.add_option("--per-rate", per_rate, "decisions kept per method and change rate")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "the experiment seed (as `intervote experiment --seed`)");
  app.add_option("out", out_path, "the workload file to write")->required();
  CLI11_PARSE(app, argc, argv);

  const iv::sim::SimConfig config;
  const std::vector<double> rates{5, 10, 15, 20, 25};
  const iv::Domain d = iv::sim::action_domain(config);
  nlohmann::json methods = nlohmann::json::object();
  for (const std::string& name : iv::sim::paper_method_names()) {
    const iv::sim::Method method = iv::sim::method_by_name(name);
    nlohmann::json& list = methods[name] = nlohmann::json::array();
    for (double rate : rates) {
      std::size_t kept = 0;
      for (std::size_t run = 0; kept < per_rate; ++run) {
        const std::uint64_t run_seed = iv::experiment::run_seed(seed, name, rate, run);
        iv::sim::Episode e(config, method, rate,
                           {iv::experiment::world_seed(seed, rate, run), run_seed});
        while (!e.done() && kept < per_rate) {
          const iv::sim::StepRecord rec = e.step();
          nlohmann::json behaviors = nlohmann::json::array();
          for (const iv::Behavior& b : *rec.behaviors)
            behaviors.push_back(iv::bench::behavior_json(d, b));
          list.push_back(
              {{"rate", rate},
               {"run", run},
               {"step", rec.step},
               {"seed", rec.decision_seed},
               {"current", iv::bench::point_json(d, *rec.current)},
               {"behaviors", std::move(behaviors)},
               {"agenda", rec.agenda},
               {"action", rec.action ? iv::bench::point_json(d, *rec.action) : nlohmann::json()}});
          ++kept;
        }
      }
    }
  }
  const nlohmann::json doc{{"format", iv::bench::kWorkloadFormat},
                           {"source",
                            {{"program", "intervote_record_workload"},
                             {"version", iv::kVersion},
                             {"experiment_seed", seed},
                             {"per_rate", per_rate},
                             {"rates", rates},
                             {"sim", "defaults (docs/simulator.md)"}}},
                           {"domain", iv::bench::domain_json(d)},
                           {"methods", methods}};
  std::ofstream out(out_path);
  out << doc.dump() << '\n';
  if (!out) {
    std::cerr << "intervote_record_workload: cannot write " << out_path << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return record(argc, argv);
  } catch (const std::exception& e) {  // an invalid configuration, out of memory
    std::cerr << "intervote_record_workload: " << e.what() << '\n';
    return 1;
  }
}
