// `intervote replay DB --run ID --html OUT.html`: a traced run as a page that plays it.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "input.hpp"
#include "intervote/draw/decision_svg.hpp"
#include "intervote/draw/replay_page.hpp"
#include "intervote/error.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "replay_source.hpp"

namespace intervote::cli {

namespace {

std::string lock_name(sim::Lock l) {
  return l == sim::Lock::no_action ? "no_action" : l == sim::Lock::blocked ? "blocked" : "none";
}
// The steps table's spelling of a lock ("" when not locked).
std::string stored_lock(sim::Lock l) {
  return l == sim::Lock::no_action ? "no-action" : l == sim::Lock::blocked ? "blocked" : "";
}

// The recomputed step against the stored one: the same position, lock and action, bit for bit
// (an episode is a function of its parameters and seed); a clear error naming the first step
// that differs otherwise (the database was written by another version, or is not this run's).
void check_step(const StoredRun& run, const StoredStep& stored, const sim::StepRecord& r) {
  std::string what;
  if (stored.step != r.step)
    what = "step number " + std::to_string(r.step);
  else if (stored.x != r.position.x || stored.y != r.position.y)
    what = "position";
  else if (stored.lock != stored_lock(r.lock))
    what = "lock";
  else if (stored.speed.has_value() != r.action.has_value() ||
           (r.action &&
            (*stored.speed != (*r.action)[0] || stored.heading.value_or(NAN) != (*r.action)[1])))
    what = "action";
  if (what.empty()) return;
  throw InputError("--run", "run " + std::to_string(run.id) +
                                " recomputed differs from its "
                                "trace at step " +
                                std::to_string(stored.step) + " (" + what +
                                "): was the database written by another version of intervote?");
}

}  // namespace

Command add_replay(CLI::App& app) {
  auto db = std::make_shared<std::string>();
  auto id = std::make_shared<std::int64_t>(0);
  auto html = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "replay",
      "Write one self-contained HTML page (no network) that plays a traced run step by step: "
      "the grid, the obstacles at each step, the agent and its trajectory, locked steps by "
      "cause, the target; play/pause, a step slider and, beside the grid, the picture of the "
      "step's decision. The run is recomputed through the library from its experiment's "
      "parameters and checked against its stored trace. See docs/visualisation.md.");
  sub->add_option("DB", *db, "results database written by `intervote experiment --trace`")
      ->required();
  sub->add_option("--run", *id,
                  "the run's id in the database's runs table (sqlite3 DB 'SELECT id, method, "
                  "rate, run FROM runs')")
      ->required()
      ->type_name("ID");
  sub->add_option("--html", *html, "the page to write")->required()->type_name("OUT.html");
  return {sub, [db, id, html] {
            const StoredRun run = read_stored_run(*db, *id);
            const RunSetup setup = run_setup(run);
            const auto domain = std::make_shared<const Domain>(sim::action_domain(setup.config));
            const ActionSelector selector(domain, setup.method.options);
            draw::ReplayRun page;
            page.width = setup.config.width;
            page.height = setup.config.height;
            sim::Episode episode = rerun(run, setup);
            // Where the episode put the agent and the target (a random placement draws them).
            const sim::Vec2 start = episode.agent().position;
            const sim::Cell target = episode.world().target();
            page.start = {start.x, start.y};
            page.target = {target.x, target.y};
            page.perception_radius = setup.config.perception_radius;
            std::ostringstream title;
            title << "intervote replay: run " << run.id << " (" << run.method << ", change rate "
                  << run.rate << " %, run " << run.run << ")";
            page.title = title.str();
            draw::SvgOptions svg;
            svg.size = 300;
            std::size_t k = 0;
            sim::Vec2 before = start;
            const auto add_frame = [&](const sim::StepRecord& r) {
              if (k >= run.steps.size())
                throw InputError("--run", "run " + std::to_string(run.id) +
                                              " recomputed takes more steps than its trace's " +
                                              std::to_string(run.steps.size()));
              check_step(run, run.steps[k++], r);
              draw::ReplayFrame f;
              f.step = r.step;
              for (const sim::Cell& c : r.world->obstacles())
                f.obstacles.push_back({c.x, c.y});
              // What the agent perceived where it decided (the episode perceives the same way).
              for (const sim::Cell& c : r.world->perceive(before, setup.config.perception_radius,
                                                          setup.config.edge == sim::Edge::obstacle))
                f.perceived.push_back({c.x, c.y});
              before = r.position;
              f.position = {r.position.x, r.position.y};
              f.lock = lock_name(r.lock);
              if (r.action) f.action = std::array<double, 2>{(*r.action)[0], (*r.action)[1]};
              f.agenda = r.agenda;
              // The step's decision again, from its inputs, to draw it: it must be the one taken.
              const Scenario s{domain, r.current, *r.behaviors, setup.method.options};
              const Decision d = selector.decide(s.behaviors, s.current, r.decision_seed);
              if (d.action != r.action)
                throw Error("replay: step " + std::to_string(r.step) +
                            "'s decision decided again differs from the episode's");
              svg.title = "Step " + std::to_string(r.step) + ": the decision";
              f.decision_svg = draw::decision_svg(s, d, svg);
              page.frames.push_back(std::move(f));
            };
            while (!episode.done())
              add_frame(episode.step());
            if (k != run.steps.size())
              throw InputError("--run", "run " + std::to_string(run.id) + " recomputed takes " +
                                            std::to_string(k) + " steps, its trace " +
                                            std::to_string(run.steps.size()));
            write_file(*html, draw::replay_html(page));
            std::cerr << "intervote: " << page.frames.size() << " steps of run " << run.id
                      << " written to " << *html << '\n';
            return 0;
          }};
}

}  // namespace intervote::cli
