// `snakebot show`: runs the built executable on the shipped example genomes and on bad files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "common/genome/genome_xml.hpp"
#include "common/run/hall_of_fame.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

using ::testing::HasSubstr;

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/";

TEST(ShowCommand, PrintsSimplifiedTreesAndDecodedLrf) {
  const CommandResult r =
      run_command(snakebot_command("show " + kGenomes + "stage1-sidewinder.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(
      r.output,
      HasSubstr("horizontal tree (10 nodes, depth 6):\n  0.3 * cos(time - segment_id * 0.6)\n"));
  EXPECT_THAT(
      r.output,
      HasSubstr("vertical tree (12 nodes, depth 5):\n  0.5 * sin(time - segment_id * 0.6)\n"));
  // Alleles 64, 200, 128: -pi/2 rad, 10 + 190 * 200/255 cm, -pi/4 + pi/2 * 128/255 rad.
  EXPECT_THAT(r.output, HasSubstr("orientation  64 -> -1.5708 rad (-90 deg)"));
  EXPECT_THAT(r.output, HasSubstr("range       200 -> 159.02 cm"));
  EXPECT_THAT(r.output, HasSubstr("threshold   128 -> 0.00307999 rad"));
  EXPECT_THAT(r.output, HasSubstr("label \"hand-written sidewinder\""));
}

TEST(ShowCommand, RawPrintsTheTreesAsStored) {
  const CommandResult r =
      run_command(snakebot_command("show --raw " + kGenomes + "stage1-sidewinder.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("  (0.25 + 0.25) * sin(time * 1 - segment_id * 0.6)\n"));
  EXPECT_THAT(r.output, HasSubstr("  0.3 * cos(time - segment_id * 0.6 + 0)\n"));
}

TEST(ShowCommand, ShowsEveryGenomeOfAPool) {
  const CommandResult r = run_command(snakebot_command("show " + kGenomes + "pool-example.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("genome 0 (0..1)"));
  EXPECT_THAT(r.output, HasSubstr("genome 1 (0..1)"));
  EXPECT_THAT(r.output, HasSubstr("fitness 1.75"));
}

TEST(ShowCommand, BadFileNamesFileAndLineAndExitsWithTwo) {
  const std::string dir = scratch_dir("show_bad");
  const std::string path = dir + "/bad.xml";
  std::ofstream(path)
      << "<genome version=\"1\">\n  <lrf orientation=\"1\" range=\"2\" threshold=\"3\"/>\n"
         "  <horizontal><adf/></horizontal>\n  <vertical><pi/></vertical>\n</genome>\n";
  const CommandResult r = run_command(snakebot_command("show " + path));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(path + ":3: <adf/> is allowed only in the vertical tree"));
  const CommandResult missing = run_command(snakebot_command("show " + dir + "/missing.xml"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("missing.xml: cannot open"));
}

// --genome K picks one genome of a pool, numbered as `show` prints them; out of range is exit 2
// with the range.
TEST(ShowCommand, GenomeKPicksOneGenomeOfAPool) {
  const CommandResult r =
      run_command(snakebot_command("show " + kGenomes + "pool-example.xml --genome 1"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("genome 1 (0..1) in " + kGenomes + "pool-example.xml"));
  EXPECT_EQ(r.output.find("genome 0 (0..1)"), std::string::npos) << r.output;
  const CommandResult out =
      run_command(snakebot_command("show " + kGenomes + "pool-example.xml --genome 2"));
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_THAT(out.output, HasSubstr("--genome 2: " + kGenomes +
                                    "pool-example.xml holds 2 genomes, 0..1; give one of them"));
  const CommandResult one =
      run_command(snakebot_command("show " + kGenomes + "sidewinder.xml --genome 1"));
  EXPECT_EQ(one.exit_code, 2) << one.output;
  EXPECT_THAT(one.output, HasSubstr("holds one genome, 0; give one of them"));
  EXPECT_EQ(
      run_command(snakebot_command("show " + kGenomes + "sidewinder.xml --genome 0")).exit_code, 0);
  EXPECT_EQ(
      run_command(snakebot_command("show " + kGenomes + "sidewinder.xml --genome -1")).exit_code,
      2);
}

// A run's hall of fame: every entry with what it records (stage, rank, fitness, generation,
// index, scene, seeds), a hall begun late says so, and a malformed file is named with its line.
TEST(ShowCommand, PrintsWhatAHallOfFameRecordsOfEachGenome) {
  const std::string dir = scratch_dir("show_hall");
  const Genome g = read_genome_file(kGenomes + "stage1-sidewinder.xml");
  const Genome h = read_genome_file(kGenomes + "sidewinder.xml");
  HallOfFame hall;
  hall.size = 4;
  hall.add_generation(Stage::Locomotion, 2, {g, h}, {200.5, 246.25},
                      {{SceneKind::Plain, Terrain::Smooth, 1}, {11}});
  hall.add_generation(Stage::Sensing, 5, {g}, {61.5},
                      {{SceneKind::Corridor, Terrain::Rough, 9}, {3, 4}});
  hall.begins = GenerationPlace{Stage::Locomotion, 2};
  const std::string path = dir + "/hall_of_fame.xml";
  std::ofstream(path) << hall_of_fame_to_xml(hall);
  const CommandResult r = run_command(snakebot_command("show " + path));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(path + ": the hall of fame begins at stage 1 generation 2"));
  EXPECT_THAT(r.output, HasSubstr("genome 0 (0..2) in " + path +
                                  ": stage 2 rank 0 (0..0), fitness 61.5, generation 5, index 0, "
                                  "in the corridor (rough terrain, map seed 9), trial seeds 3, 4\n"
                                  "LRF chromosome:\n"));
  EXPECT_THAT(r.output, HasSubstr("genome 1 (0..2) in " + path +
                                  ": stage 1 rank 0 (0..1), fitness 246.25, generation 2, index 1, "
                                  "on the plain, trial seed 11\n"));
  EXPECT_THAT(r.output, HasSubstr("genome 2 (0..2) in " + path + ": stage 1 rank 1 (0..1)"));
  EXPECT_THAT(r.output, HasSubstr("0.3 * cos(time - segment_id * 0.6)"));
  const CommandResult one = run_command(snakebot_command("show " + path + " --genome 2"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(one.output.find("genome 0 (0..2)"), std::string::npos) << one.output;
  EXPECT_THAT(one.output, HasSubstr("genome 2 (0..2)"));
  const CommandResult out = run_command(snakebot_command("show " + path + " --genome 3"));
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_THAT(out.output, HasSubstr("--genome 3: " + path + " holds 3 genomes, 0..2"));
  // A malformed entry: the file and the entry's line.
  std::string text = hall_of_fame_to_xml(hall);
  text.replace(text.find("trial_seeds=\"11\""), 16, "trial_seeds=\"x\"");
  std::ofstream(path, std::ios::trunc) << text;
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(
              text.begin(),
              text.begin() + static_cast<std::ptrdiff_t>(text.find("trial_seeds=\"x\"")), '\n'));
  const CommandResult bad = run_command(snakebot_command("show " + path));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr(path + ":" + std::to_string(line) +
                                    ": <entry> attribute trial_seeds=\"x\" is not a list"));
  // Cut short: malformed XML, with its line.
  std::ofstream(path, std::ios::trunc) << text.substr(0, text.size() / 2);
  const CommandResult cut = run_command(snakebot_command("show " + path));
  EXPECT_EQ(cut.exit_code, 2) << cut.output;
  EXPECT_THAT(cut.output, HasSubstr(path + ":"));
  EXPECT_THAT(cut.output, HasSubstr("malformed XML"));
}

}  // namespace
}  // namespace snakebot::testing
