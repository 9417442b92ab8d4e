// best.xml, best.txt and hall_of_fame.xml: each written and read back equal.
#include "common/run/best_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/genome/genome_xml.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using testing::input_error_of;

class BestFiles : public testing::ScratchDirTest {};

TEST_F(BestFiles, EachFileIsReadBackAsWritten) {
  const Genome g =
      read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml");
  EXPECT_EQ(read_best_text(dir_), std::nullopt);
  write_best(dir_, g, 42.5);
  EXPECT_EQ(read_best_genome(dir_, GenomeRules{}), g);
  EXPECT_EQ(read_best_text(dir_), "fitness 42.5\n" + describe_genome(g));
  HallOfFame hall;
  hall.add_generation(Stage::Sensing, 2, {g}, {42.5},
                      GenerationTrials{SceneSpec{SceneKind::Corridor, Terrain::Smooth, 1}, {3}});
  write_hall_of_fame(dir_, hall);
  EXPECT_EQ(read_hall_of_fame_file(dir_ / kHallOfFameFile), hall);
  EXPECT_THAT(input_error_of([&] { read_hall_of_fame_file(dir_ / "none.xml"); }),
              HasSubstr("none.xml"));
}

}  // namespace
}  // namespace snakebot
