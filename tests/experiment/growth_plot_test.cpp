// benchmarks/plot_growth.py on a small growth CSV written here, through the real interpreter.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>

#include "intervote/experiment/growth.hpp"
#include "support.hpp"

using namespace intervote::experiment;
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

TEST(growth_plot, DrawsTheFiguresAsPngAndSvg) {
  TempDir dir;
  GrowthOptions o;
  o.shapes = {GrowthShape::interval, GrowthShape::box, GrowthShape::polygon};  // polygon skipped
  o.components = {1, 2};
  o.restrictions = {1, 2, 4, 8};
  o.agenda_cap = 20;  // the adversarial interval series over two components hits it at 8
  o.heap.mark = [] {};
  o.heap.peak = [] { return std::size_t{4096}; };
  const auto rows = run_growth(o);
  {
    std::ofstream out(dir.file("growth.csv"));
    write_growth_csv(out, rows);
  }
  const auto out = dir.file("figures");
  const Outcome o1 = plot(quoted(dir.file("growth.csv")) + " " + quoted(out));
  ASSERT_EQ(o1.status, 0) << o1.output;
  for (const char* name : {"growth_entries", "growth_cells", "growth_time", "growth_memory"})
    for (const char* ext : {".png", ".svg"}) {
      const auto figure = out / (std::string(name) + ext);
      ASSERT_TRUE(std::filesystem::exists(figure)) << figure << '\n' << o1.output;
      EXPECT_GT(std::filesystem::file_size(figure), 1000u) << figure;
    }
  std::ifstream png(out / "growth_entries.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(growth_plot, ClearErrors) {
  TempDir dir;
  const Outcome missing = plot(quoted(dir.file("missing.csv")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("missing.csv: no such file"), std::string::npos) << missing.output;

  std::ofstream(dir.file("other.csv")) << "a,b\n1,2\n";
  const Outcome other = plot(quoted(dir.file("other.csv")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.output.find("not a CSV of intervote growth"), std::string::npos) << other.output;

  {
    GrowthOptions o;
    o.shapes = {GrowthShape::polygon};  // no solver here: every row skipped
    o.restrictions = {1};
    std::ofstream out(dir.file("skipped.csv"));
    write_growth_csv(out, run_growth(o));
  }
  const Outcome skipped = plot(quoted(dir.file("skipped.csv")) + " " + quoted(dir.file("o")));
  EXPECT_EQ(skipped.status, 2);
  EXPECT_NE(skipped.output.find("no measured case"), std::string::npos) << skipped.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o")));

  const Outcome help = plot("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("FILE.csv OUTDIR"), std::string::npos) << help.output;
}
