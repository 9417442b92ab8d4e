// The "Best genomes" section: the best run's infix text, and the Eq. 1 check of the genomes given.
#include "report/best_genomes.hpp"
#include "support/experiment_fixture.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace snakebot::report {
namespace {

class BestGenomesTest : public testing::ExperimentFolderTest {};

using testing::spit;

TEST_F(BestGenomesTest, ShowInfixAndTheEq1Check) {
  spit(dir_ / "gt" / "run-02" / "best.txt",
       "horizontal: 0.45 * sin(segment_id + time + 1.5)\nvertical: adf");
  const ExperimentFolder ex = read_experiment_folder(dir_);
  // Without genomes: the infix text and "not checked".
  std::string md = best_genomes_markdown(ex, {}, {});
  EXPECT_NE(md.find("### gt\n\nBest finished run: run-02, fitness 125.0"), std::string::npos) << md;
  EXPECT_NE(md.find("```\nhorizontal: 0.45 * sin(segment_id + time + 1.5)\nvertical: adf\n```"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### canonical\n\nBest finished run: run-03, fitness 105.0"), std::string::npos)
      << md;
  EXPECT_NE(md.find("(no best.txt)"), std::string::npos) << md;
  EXPECT_NE(md.find("Eq. 1 form: not checked (no genome read)."), std::string::npos) << md;

  // With genomes: gt run-02 has C1 · sin(ID + time + C2) as its horizontal output, run-01 one
  // nested in a cos, canonical run-00 none.
  const auto n = [](Symbol s, double v = 0.0) { return Node{s, v}; };
  std::vector<BestOfRun> genomes(3);
  genomes[0] = {"gt", 2, {}};
  genomes[0].genome.horizontal.nodes = {n(Symbol::Mul),  n(Symbol::Constant, 0.45), n(Symbol::Sin),
                                        n(Symbol::Add),  n(Symbol::SegmentId),      n(Symbol::Add),
                                        n(Symbol::Time), n(Symbol::Constant, 1.5)};
  genomes[0].genome.vertical.nodes = {n(Symbol::Adf)};
  genomes[1] = {"gt", 1, {}};
  genomes[1].genome.horizontal.nodes = {n(Symbol::Cos), n(Symbol::Sin), n(Symbol::Add),
                                        n(Symbol::SegmentId), n(Symbol::Time)};
  genomes[1].genome.vertical.nodes = {n(Symbol::Adf)};
  genomes[2] = {"canonical", 0, {}};
  genomes[2].genome.horizontal.nodes = {n(Symbol::Lrf)};
  genomes[2].genome.vertical.nodes = {n(Symbol::Lrf)};
  md = best_genomes_markdown(ex, genomes, {});
  EXPECT_NE(
      md.find("This genome has a part of the Eq. 1 form: horizontal: 0.45 · sin(ID + time + 1.5), "
              "a term of the output."),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("Genomes with an Eq. 1 part: 2 of 2 finished runs (1 as a term of the "
                    "output); 2 of 2 successful (fitness > 100) runs."),
            std::string::npos)
      << md;
  // canonical's best run (03) was not supplied; its run-00 was.
  EXPECT_NE(md.find("Genomes with an Eq. 1 part: 0 of 1 finished runs (0 as a term of the "
                    "output); 0 of 0 successful"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace snakebot::report
