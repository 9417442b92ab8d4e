// One run's convergence: a panel per stage with its data file, the lettered titles, where rough
// terrain switched on, the legend, and an InputError for a run without a generation.
#include "report/run_convergence.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/base/errors.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

// The titles of a gnuplot script, in order (plain string search: GCC 12's <regex> trips
// -Wmaybe-uninitialized under the sanitizer build).
std::vector<std::string> titles(const std::string& gp) {
  const std::string prefix = "set title '";
  std::vector<std::string> out;
  for (std::size_t at = gp.find(prefix); at != std::string::npos;
       at = gp.find(prefix, at + prefix.size())) {
    const std::size_t from = at + prefix.size();
    const std::size_t to = gp.find('\'', from);
    if (to == std::string::npos) break;
    out.push_back(gp.substr(from, to - from));
  }
  return out;
}

class RunConvergenceTest : public snakebot::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    // Five sensorless generations, then stage-2 bests 40, 50, 55, rough from generation 1.
    std::vector<StatsRow> rows;
    for (std::uint32_t g = 0; g < 5; ++g)
      rows.push_back(testing::stats_row(Stage::Locomotion, g, 30.0 + g));
    const std::vector<double> bests = {40, 50, 55};
    for (std::uint32_t g = 0; g < bests.size(); ++g) {
      StatsRow r = testing::stats_row(Stage::Sensing, g, bests[g],
                                      g >= 1 ? Terrain::Rough : Terrain::Smooth);
      r.mean = bests[g] / 2;
      r.median = bests[g] / 3;
      r.std_dev = 5;
      rows.push_back(r);
    }
    testing::write_run_folder(dir_ / "run", testing::corridor_summary(55, 2), rows,
                              {"run.approach=\"gt\""});
  }
};

TEST_F(RunConvergenceTest, APanelPerStage) {
  const RunFolder run = read_run_folder(dir_ / "run");
  const fs::path out = dir_ / "one";
  write_run_convergence(run, out, "convergence", Rendering::ScriptsOnly, 100.0);
  EXPECT_EQ(slurp(out / "convergence_stage2.dat"),
            "# generation best mean median std rough\n0 40 20 13.3333 5 0\n1 50 25 16.6667 5 "
            "1\n2 55 27.5 18.3333 5 1\n");
  EXPECT_TRUE(fs::exists(out / "convergence_stage1.dat"));
  const std::string gp = slurp(out / "convergence.gp");
  EXPECT_EQ(titles(gp), (std::vector<std::string>{"(a) stage 1 (sensorless, plain)",
                                                  "(b) stage 2 (corridor)"}));
  // Where rough terrain switched on: stage-2 generation 1, fitness 50.
  EXPECT_NE(gp.find("$rough2 << EOD\n1 50\nEOD\n"), std::string::npos) << gp;
  for (const char* entry : {"'best'", "'population mean ± sd'", "'population median'",
                            "'rough terrain switched on'", "'fitness 100'"})
    EXPECT_NE(gp.find(entry), std::string::npos) << entry;
}

TEST_F(RunConvergenceTest, ARunWithoutAGenerationIsAnInputError) {
  RunFolder empty = read_run_folder(dir_ / "run");
  empty.rows.clear();
  EXPECT_THROW(
      write_run_convergence(empty, dir_ / "one", "convergence", Rendering::ScriptsOnly, 100.0),
      InputError);
}

}  // namespace
}  // namespace snakebot::report
