// The [fitness] table: its defaults, those of a run folder written before the trial policies, and
// the names of every key with a choice.
#include "common/trial/fitness_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "support/input_error.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using testing::input_error_of;

FitnessConfig read(const std::string& text, const FitnessConfig& defaults = {}) {
  const toml::table t = parse_toml_text(text, "c.toml");
  TableReader root(t, "c.toml");
  TableReader fitness = root.sub("fitness");
  const FitnessConfig f = read_fitness_config(fitness, defaults);
  fitness.finish();
  return f;
}

TEST(FitnessConfig, ReadsEveryKeyAndDefaultsTheOthers) {
  const FitnessConfig f = read(
      "[fitness]\ntrials = 3\naggregate = \"median\"\ntrial_seeds = \"stage\"\nmap = \"run\"\n"
      "map_seed = 9\ncurriculum = \"rough\"\nrough_threshold = 50\n");
  EXPECT_EQ(f.trials, 3);
  EXPECT_EQ(f.aggregate, FitnessAggregate::Median);
  EXPECT_EQ(f.trial_seeds, TrialSeedPolicy::Stage);
  EXPECT_EQ(f.map, MapPolicy::Run);
  EXPECT_EQ(f.map_seed, 9u);
  EXPECT_EQ(f.curriculum, Curriculum::AlwaysRough);
  EXPECT_EQ(f.rough_threshold, 50.0);
  const FitnessConfig d = read("");
  EXPECT_EQ(d.trial_seeds, TrialSeedPolicy::Generation);
  EXPECT_EQ(d.map, MapPolicy::Generation);
  EXPECT_EQ(d.aggregate, FitnessAggregate::Mean);
  // A config.toml of a snakebot before the policies ran "stage" and "fixed".
  const FitnessConfig legacy = read("[fitness]\ntrials = 2\n", legacy_fitness_defaults());
  EXPECT_EQ(legacy.trials, 2);
  EXPECT_EQ(legacy.trial_seeds, TrialSeedPolicy::Stage);
  EXPECT_EQ(legacy.map, MapPolicy::Fixed);
}

TEST(FitnessConfig, ChoicesListTheNameTable) {
  EXPECT_THAT(input_error_of([] { read("[fitness]\naggregate = \"average\"\n"); }),
              HasSubstr("must be one of mean, median, min, not \"average\""));
  EXPECT_THAT(input_error_of([] { read("[fitness]\ncurriculum = \"x\"\n"); }),
              HasSubstr("must be one of threshold, smooth, rough"));
  for (Curriculum c :
       {Curriculum::RoughAfterThreshold, Curriculum::AlwaysSmooth, Curriculum::AlwaysRough})
    EXPECT_EQ(from_name(kCurriculumNames, curriculum_name(c)), c);
}

}  // namespace
}  // namespace snakebot
