#include "common/run/checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

Genome small_genome(double c) {
  Genome g;
  g.lrf.alleles = {1, 2, 3};
  g.horizontal = Tree{{{Symbol::Mul}, {Symbol::Constant, c}, {Symbol::Sin}, {Symbol::Time}}};
  g.vertical = Tree{{{Symbol::Add}, {Symbol::Adf}, {Symbol::Lrf}}};
  return g;
}

CheckpointState sample() {
  CheckpointState s;
  s.config_text = "[run]\napproach = \"gt\"\n";
  s.stage = Stage::Sensing;
  s.generation = 7;
  s.terrain = Terrain::Rough;
  s.status = RunStatus::Finished;
  s.evaluations = 1600;
  s.simulations = 1234;
  s.operator_give_ups = 5;
  s.wall_seconds = 12.5;
  s.population = {small_genome(0.1), small_genome(1.0 / 3.0)};
  s.fitness = {61.25, 0.1 + 0.2};
  s.pool = {small_genome(0.45)};
  s.pool_fitness = {130.0};
  s.best = small_genome(0.1);
  s.best_fitness = 61.25;
  s.best_generation = 5;
  s.best_terrain = Terrain::Rough;
  s.stats_rows = "2,0,10,10,1,0.5,0.5,0.1,12,0,0.100\n";
  s.cache = {CacheEntry{GenomeKey{1, 2}, SceneSpec{SceneKind::Plain, Terrain::Smooth, 9}, 77,
                        TrialStatus::Unstable, 0.0},
             CacheEntry{GenomeKey{~0ULL, 3}, SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 5,
                        TrialStatus::Ok, 99.125}};
  HallOfFame hall;
  hall.size = 3;
  hall.add_generation(Stage::Locomotion, 4, {small_genome(2)}, {150.5},
                      GenerationTrials{SceneSpec{SceneKind::Plain, Terrain::Smooth, 1}, {8, 9}});
  hall.add_generation(Stage::Sensing, 5, {small_genome(0.1), small_genome(0.45)}, {61.25, 3},
                      GenerationTrials{SceneSpec{SceneKind::Corridor, Terrain::Rough, 77}, {1, 2}});
  s.hall_of_fame = hall;
  return s;
}

void expect_equal(const CheckpointState& a, const CheckpointState& b) {
  EXPECT_EQ(a.config_text, b.config_text);
  EXPECT_EQ(a.stage, b.stage);
  EXPECT_EQ(a.generation, b.generation);
  EXPECT_EQ(a.terrain, b.terrain);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.simulations, b.simulations);
  EXPECT_EQ(a.operator_give_ups, b.operator_give_ups);
  EXPECT_EQ(a.wall_seconds, b.wall_seconds);
  EXPECT_EQ(a.population, b.population);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.pool, b.pool);
  EXPECT_EQ(a.pool_fitness, b.pool_fitness);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_EQ(a.best_generation, b.best_generation);
  EXPECT_EQ(a.best_terrain, b.best_terrain);
  EXPECT_EQ(a.stats_rows, b.stats_rows);
  EXPECT_EQ(a.cache, b.cache);
  EXPECT_EQ(a.hall_of_fame, b.hall_of_fame);
  // Catches any field not listed above.
  EXPECT_TRUE(a == b);
}

TEST(Checkpoint, TextRoundTripIsExact) {
  const CheckpointState s = sample();
  expect_equal(checkpoint_from_text(checkpoint_to_text(s), "cp"), s);
}

TEST(Checkpoint, TruncationAtAnyPointIsDetected) {
  const std::string text = checkpoint_to_text(sample());
  // Cuts in the body, just before the digest line and inside its numbers.
  const std::size_t mark = text.rfind("<!-- snakebot-checkpoint-digest");
  for (std::size_t cut :
       {std::size_t{0}, std::size_t{10}, text.size() / 2, mark - 1, mark, mark + 40}) {
    try {
      checkpoint_from_text(text.substr(0, cut), "run/checkpoint.xml");
      ADD_FAILURE() << "cut at " << cut << " was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("run/checkpoint.xml"));
    }
  }
}

TEST(Checkpoint, AlteredContentIsCorrupt) {
  std::string text = checkpoint_to_text(sample());
  const auto pos = text.find("generation=\"7\"");
  ASSERT_NE(pos, std::string::npos);
  text[pos + 12] = '8';
  try {
    checkpoint_from_text(text, "cp.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("corrupt"));
  }
}

// A checkpoint without the best genome's generation (written before the trial policies) cannot
// say which trials scored it: refused, saying why, never read with a guess.
TEST(Checkpoint, OneWithoutTheBestGenerationIsRefused) {
  const std::string text = checkpoint_to_text(sample());
  std::string body = text.substr(0, text.rfind("<!-- snakebot-checkpoint-digest "));
  const auto pos = body.find(" best_generation=\"5\"");
  ASSERT_NE(pos, std::string::npos);
  body.erase(pos, std::string(" best_generation=\"5\"").size());
  char digest[96];
  std::snprintf(digest, sizeof digest, "bytes=%zu fnv1a64=%016llx -->\n", body.size(),
                static_cast<unsigned long long>(fnv1a64(body)));
  try {
    checkpoint_from_text(body + "<!-- snakebot-checkpoint-digest " + digest, "old.xml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("old.xml: <state> has no best_generation"));
    EXPECT_THAT(e.what(), HasSubstr("start it again"));
  }
}

// A checkpoint of a snakebot before the hall of fame reads without one (the resumed run starts
// its hall there: master/evolution.hpp).
TEST(Checkpoint, OneWithoutAHallOfFameReadsWithNone) {
  CheckpointState s = sample();
  s.hall_of_fame.reset();
  const std::string text = checkpoint_to_text(s);
  EXPECT_EQ(text.find("hall_of_fame"), std::string::npos);
  const CheckpointState back = checkpoint_from_text(text, "old.xml");
  EXPECT_FALSE(back.hall_of_fame.has_value());
  expect_equal(back, s);
  // A damaged one is named with its line, as any part of the checkpoint.
  std::string body = checkpoint_to_text(sample());
  body = body.substr(0, body.rfind("<!-- snakebot-checkpoint-digest "));
  const auto pos = body.find("rank=\"1\"");
  ASSERT_NE(pos, std::string::npos);
  body.replace(pos, std::string("rank=\"1\"").size(), "rank=\"7\"");
  char digest[96];
  std::snprintf(digest, sizeof digest, "bytes=%zu fnv1a64=%016llx -->\n", body.size(),
                static_cast<unsigned long long>(fnv1a64(body)));
  try {
    checkpoint_from_text(body + "<!-- snakebot-checkpoint-digest " + digest, "cp.xml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cp.xml:"));
    EXPECT_THAT(e.what(), HasSubstr("rank=\"7\" is not its place 1"));
  }
}

TEST(Checkpoint, WriteKeepsThePreviousOne) {
  const fs::path dir = testing::fresh_scratch_dir("checkpoint");
  CheckpointState s = sample();
  write_checkpoint(dir.string(), s);
  EXPECT_FALSE(fs::exists(dir / kPreviousCheckpointFile));
  s.generation = 8;
  write_checkpoint(dir.string(), s);
  EXPECT_EQ(read_checkpoint((dir / kCheckpointFile).string()).generation, 8u);
  EXPECT_EQ(read_checkpoint((dir / kPreviousCheckpointFile).string()).generation, 7u);
  // Nothing else is left behind: no temporary file of the atomic writes.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{kPreviousCheckpointFile, kCheckpointFile}));
  fs::remove_all(dir);
}

// After a resume with --fallback-previous, checkpoint.xml is damaged and checkpoint.prev.xml the
// only good checkpoint: the next write must not copy the damaged one over it (a crash or a full
// disk before the new checkpoint.xml is complete would leave no valid checkpoint).
TEST(Checkpoint, ADamagedCheckpointIsNeverCopiedOverThePreviousOne) {
  const fs::path dir = testing::fresh_scratch_dir("checkpoint_damaged");
  CheckpointState s = sample();
  EXPECT_EQ(write_checkpoint(dir.string(), s), CheckpointRotation::First);
  s.generation = 8;
  EXPECT_EQ(write_checkpoint(dir.string(), s), CheckpointRotation::Kept);
  // One byte flipped, and the file cut short: each is damaged.
  const std::string good = read_text_file((dir / kCheckpointFile).string());
  EXPECT_TRUE(checkpoint_intact(good));
  std::string flipped = good;
  flipped[flipped.size() / 3] ^= 1;
  for (const std::string& damaged : {flipped, good.substr(0, good.size() / 2)}) {
    EXPECT_FALSE(checkpoint_intact(damaged));
    std::ofstream(dir / kCheckpointFile, std::ios::trunc | std::ios::binary) << damaged;
    s.generation = 9;
    EXPECT_EQ(write_checkpoint(dir.string(), s), CheckpointRotation::Damaged);
    EXPECT_EQ(read_checkpoint((dir / kCheckpointFile).string()).generation, 9u);
    EXPECT_EQ(read_checkpoint((dir / kPreviousCheckpointFile).string()).generation, 7u);
  }
  // Once checkpoint.xml is whole again, rotation resumes.
  s.generation = 10;
  EXPECT_EQ(write_checkpoint(dir.string(), s), CheckpointRotation::Kept);
  EXPECT_EQ(read_checkpoint((dir / kPreviousCheckpointFile).string()).generation, 9u);
  fs::remove_all(dir);
}

TEST(Checkpoint, MissingFileIsAnInputError) {
  EXPECT_THROW(read_checkpoint("/nonexistent/checkpoint.xml"), InputError);
}

}  // namespace
}  // namespace snakebot
