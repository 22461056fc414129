// benchmarks/plot_experiment.py on a small database written here, through the real interpreter.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>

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

Outcome plot(const std::string& arguments) {
  const std::string command =
      std::string(INTERVOTE_PYTHON) + " " + INTERVOTE_PLOT_SCRIPT + " " + arguments + " 2>&1";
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

TEST(experiment_plot, ClearErrors) {
  TempDir dir;
  const Outcome missing = plot(quoted(dir.file("missing.sqlite")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("missing.sqlite: no such file"), std::string::npos)
      << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing.sqlite")));

  std::ofstream{dir.file("empty.sqlite")};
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
