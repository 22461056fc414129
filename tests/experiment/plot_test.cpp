// benchmarks/plot_experiment.py and plot_selectors.py on small databases written here, through
// the real interpreter.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "intervote/experiment/runner.hpp"
#include "support.hpp"

using namespace intervote::experiment;
using intervote::experiment::test::fake_result;
using intervote::experiment::test::TempDir;

namespace {

struct Outcome {
  int status = -1;
  std::string output;  // standard output and error
};

Outcome run_script(const char* script, const std::string& arguments) {
  const std::string command =
      std::string(INTERVOTE_PYTHON) + " " + script + " " + arguments + " 2>&1";
  Outcome o;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return o;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
    o.output.append(buffer, n);
  const int status = pclose(pipe);
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

Outcome plot(const std::string& arguments) {
  return run_script(INTERVOTE_PLOT_SCRIPT, arguments);
}

std::string quoted(const std::filesystem::path& p) {
  std::string out(1, '\'');
  out += p.string();
  out += '\'';
  return out;
}

}  // namespace

TEST(experiment_plot, DrawsTheFourFiguresAsPngAndSvg) {
  TempDir dir;
  const auto file = dir.file("small.sqlite");
  {
    Store store(file);
    const std::int64_t id = store.open_experiment({{"config", "fake"}}, 4);
    RunnerOptions options;
    options.jobs = 2;
    options.progress_style = ProgressStyle::none;
    run_experiment(store, id,
                   make_plan({"no-indiff-1", "median-after", "custom"}, {5, 15, 25}, 6, 4),
                   fake_result, options);
  }
  const auto out = dir.file("figures");
  const Outcome o = plot(quoted(file) + " " + quoted(out));
  ASSERT_EQ(o.status, 0) << o.output;
  for (const char* name : {"decision_time", "steps", "locked", "success"})
    for (const char* ext : {".png", ".svg"}) {
      const auto figure = out / (std::string(name) + ext);
      ASSERT_TRUE(std::filesystem::exists(figure)) << figure << '\n' << o.output;
      EXPECT_GT(std::filesystem::file_size(figure), 1000u) << figure;
    }
  std::ifstream png(out / "locked.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// A sweep's file holds an experiment per world: --world picks one by name.
TEST(experiment_plot, ChoosesAWorldOfASweep) {
  TempDir dir;
  const auto file = dir.file("sweep.sqlite");
  {
    Store store(file);
    RunnerOptions options;
    options.progress_style = ProgressStyle::none;
    for (const char* world : {"open", "dense"}) {
      const std::int64_t id = store.open_experiment({{"world", world}}, 4);
      run_experiment(store, id, make_plan({"median-after"}, {5, 15}, 3, 4), fake_result, options);
    }
  }
  const Outcome dense = plot(quoted(file) + " " + quoted(dir.file("dense")) + " --world dense");
  EXPECT_EQ(dense.status, 0) << dense.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("dense") / "locked.svg")) << dense.output;
  EXPECT_EQ(dense.output.find("holds experiments"), std::string::npos) << dense.output;
  const Outcome unknown = plot(quoted(file) + " " + quoted(dir.file("o")) + " --world wrap");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.output.find("no world 'wrap' (there are: open, dense)"), std::string::npos)
      << unknown.output;
}

TEST(experiment_plot, ClearErrors) {
  TempDir dir;
  const Outcome missing = plot(quoted(dir.file("missing.sqlite")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("missing.sqlite: no such file"), std::string::npos)
      << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing.sqlite")));

  std::ofstream{dir.file("empty.sqlite")}.close();  // an empty file
  const Outcome empty = plot(quoted(dir.file("empty.sqlite")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.output.find("empty"), std::string::npos) << empty.output;

  std::ofstream(dir.file("text.sqlite")) << std::string(500, 't');
  const Outcome text = plot(quoted(dir.file("text.sqlite")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(text.status, 2);
  EXPECT_NE(text.output.find("not an SQLite database"), std::string::npos) << text.output;

  {
    Store store(dir.file("norun.sqlite"));
    store.open_experiment({{"config", "fake"}}, 4);
  }
  const Outcome norun = plot(quoted(dir.file("norun.sqlite")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(norun.status, 2);
  EXPECT_NE(norun.output.find("has no runs"), std::string::npos) << norun.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o")));

  const Outcome help = plot("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("FILE.sqlite OUTDIR"), std::string::npos) << help.output;
}

TEST(experiment_plot, SelectorTableFromHandPickedRuns) {
  TempDir dir;
  const auto file = dir.file("selectors.sqlite");
  {
    Store store(file);
    // Two methods that differ only in their selector, as intervote experiment records them.
    const nlohmann::json a = {{"name", "a"},
                              {"vote", {{"rule", "inverse-borda"}}},
                              {"select", {{"method", "median"}, {"sigma", 0.1}}}};
    nlohmann::json b = a;
    b["name"] = "b";
    b["select"]["method"] = "uniform";
    const std::int64_t id = store.open_experiment({{"methods", {b, a}}}, 4);
    const auto run = [](const char* method, std::size_t index, bool success, std::size_t steps,
                        std::size_t locked, double us, std::optional<double> smoothness,
                        std::optional<double> clearance) {
      intervote::sim::RunResult r;
      r.method = method;
      r.rate = 5;
      r.run = index;
      r.success = success;
      r.steps = steps;
      r.locked_blocked = locked;
      r.decision_us_mean = us + 1;
      r.decision_us_median = us;
      r.smoothness = smoothness;
      r.clearance_min = clearance;
      return r;
    };
    store.write_run(id, run("a", 0, true, 30, 3, 4, 10, 0.5));
    store.write_run(id, run("a", 1, false, 200, 100, 6, 20, 0.25));
    store.write_run(id, run("b", 0, true, 40, 0, 2, std::nullopt, std::nullopt));
  }
  const auto out = dir.file("out");
  const Outcome o = run_script(INTERVOTE_SELECTORS_SCRIPT, quoted(file) + " " + quoted(out));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_EQ(o.output.find("differ beyond"), std::string::npos) << o.output;
  // By hand: a's success 1 of 2, Wilson's interval 0.5 ± 1.96 sqrt(0.25/2 + 1.96²/16) /
  // (1 + 1.96²/2) = 0.5 ± 0.405; steps of the one success, 30; locked 10 % and 50 %: 30 ±
  // t(1) · sd / sqrt(2) = 12.706 · 28.28 / 1.414 = 254.12; smoothness 15 ± 12.706 · 5;
  // clearance 0.375 ± 12.706 · 0.125; decision 5 ± 12.706 · 1; its mean 6. b's one success:
  // Wilson (20.7 %, 100 %); no smoothness, no clearance: a dash.
  const std::string table = o.output;
  EXPECT_NE(table.find("| `median` | `a` | 2 | 50.0 (9.5–90.5) | 30.0 | 30.00 ± 254.12 | "
                       "15.00 ± 63.53 | 0.375 ± 1.588 | 5.0 ± 12.7 | 6.0 |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| `uniform` | `b` | 1 | 100.0 (20.7–100.0) | 40.0 | 0.00 | – | – | "
                       "2.0 | 3.0 |"),
            std::string::npos)
      << table;
  EXPECT_LT(table.find("`median`"), table.find("`uniform`"));  // docs/design.md §3.7's order
  std::ifstream md(out / "selectors.md");
  std::stringstream written;
  written << md.rdbuf();
  EXPECT_NE(table.find(written.str()), std::string::npos);  // the file is what was printed
  for (const char* ext : {".png", ".svg"}) {
    const auto figure = out / (std::string("selectors") + ext);
    ASSERT_TRUE(std::filesystem::exists(figure)) << figure << '\n' << o.output;
    EXPECT_GT(std::filesystem::file_size(figure), 1000u) << figure;
  }

  const Outcome missing = run_script(INTERVOTE_SELECTORS_SCRIPT,
                                     quoted(dir.file("missing.sqlite")) + " " + quoted(out));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("missing.sqlite: no such file"), std::string::npos)
      << missing.output;
}
