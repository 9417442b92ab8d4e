// summary.json: every field written and read back equal (the types compare with a defaulted
// operator==), the layout kept, the committed results of older snakebots still read, and bad
// input named by file, line and key.
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cfloat>
#include <cstdint>
#include <string>

#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using testing::input_error_of;

// A summary with every field set, none to its default.
RunSummary full_summary() {
  RunSummary s;
  s.status = RunStatus::Stopped;
  s.approach = "seeding";
  s.seed = UINT64_MAX;
  s.best_fitness = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  s.stage = Stage::Locomotion;
  s.generation = UINT32_MAX;
  s.evaluations = 123456789012345ull;
  s.simulations = 98765;
  s.wall_seconds = 257.973;
  s.reached_target = true;
  s.master_cpu_seconds = 3.129;
  s.ranks = 5;
  s.unstable_trials = 7;
  s.escaped_trials = 8;
  s.crossover_give_ups = 9;
  s.mutation_give_ups = 10;
  s.pool_size = 6;
  s.pool_genomes = 4;
  s.best_trials = BestTrials{Stage::Sensing,
                             31,
                             SceneSpec{SceneKind::Corridor, Terrain::Rough, UINT64_MAX - 1},
                             {18446744073709551615ull, 0, 3}};
  s.master_peak_rss_mib = 23.08984375;
  s.worker_peak_rss_mib = {19.5, std::nullopt, 1.0 / 3.0};
  s.worker_cpu_seconds = {101.25, std::nullopt, 0.0};
  return s;
}

TEST(Summary, RoundTripsEveryField) {
  const RunSummary s = full_summary();
  const std::string text = format_summary(s);
  EXPECT_EQ(parse_summary(text, "s.json"), s) << text;
  EXPECT_EQ(format_summary(parse_summary(text, "s.json")), text);
  // Without the keys older snakebots did not write.
  RunSummary bare;
  bare.approach = "gt";
  EXPECT_EQ(parse_summary(format_summary(bare), "s.json"), bare);
  // Doubles come back bit for bit, whatever their size.
  for (double v : {DBL_MIN, DBL_MAX, 1e-300, -0.0, 56.067031088540809, 1.0 / 3.0, 120.0}) {
    RunSummary d = bare;
    d.best_fitness = v;
    d.wall_seconds = v;
    EXPECT_EQ(parse_summary(format_summary(d), "s.json"), d) << v;
  }
}

TEST(Summary, KeepsTheLayoutOfEarlierSnakebots) {
  const std::string text = format_summary(full_summary());
  EXPECT_THAT(text, HasSubstr("{\n  \"status\": \"stopped\",\n  \"approach\": \"seeding\",\n"));
  EXPECT_THAT(text, HasSubstr("\"seed\": 18446744073709551615,\n"));
  EXPECT_THAT(text, HasSubstr("\"best_fitness\": 0.30000000000000004,\n"));
  EXPECT_THAT(text, HasSubstr("\"escaped_trials\": 8,\n  \"crossover_give_ups\": 9,\n"));
  EXPECT_THAT(text, HasSubstr("\"pool_size\": 6,\n  \"pool_genomes\": 4,\n  \"best_stage\": 2,\n"));
  EXPECT_THAT(text, HasSubstr("\"best_trial_seeds\": [18446744073709551615, 0, 3],\n"));
  EXPECT_THAT(text, HasSubstr("\"master_peak_rss_mib\": 23.08984375,\n"
                              "  \"worker_peak_rss_mib\": [19.5, null, 0.3333333333333333],\n"
                              "  \"worker_cpu_seconds\": [101.25, null, 0.0]\n}\n"));
}

// The committed mid-scale results (with trial counts and the best genome's trials) and the
// older laptop ones (without) are read as they are.
TEST(Summary, ReadsTheCommittedResults) {
  const std::string root = SNAKEBOT_SOURCE_DIR;
  const std::optional<RunSummary> mid = read_summary(root + "/results/mid/gt/run-00");
  ASSERT_TRUE(mid.has_value());
  EXPECT_EQ(mid->status, RunStatus::Finished);
  EXPECT_EQ(mid->approach, "gt");
  EXPECT_EQ(mid->seed, 5928605263235682002ull);
  EXPECT_EQ(mid->best_fitness, 56.067031088540809);
  EXPECT_EQ(mid->stage, Stage::Sensing);
  EXPECT_EQ(mid->generation, 19u);
  EXPECT_EQ(mid->evaluations, 2000u);
  EXPECT_EQ(mid->wall_seconds, 257.973);
  EXPECT_EQ(mid->ranks, 3);
  EXPECT_EQ(mid->unstable_trials, 0u);
  EXPECT_EQ(mid->crossover_give_ups, std::nullopt);
  EXPECT_EQ(mid->pool_genomes, 6u);
  EXPECT_EQ(mid->best_trials, (BestTrials{Stage::Sensing,
                                          2,
                                          SceneSpec{SceneKind::Corridor, Terrain::Smooth, 1},
                                          {1761415592090088235ull}}));
  const std::optional<RunSummary> laptop = read_summary(root + "/results/laptop/n1/gt/run-00");
  ASSERT_TRUE(laptop.has_value());
  EXPECT_EQ(laptop->best_fitness, 73.827363106407531);
  EXPECT_EQ(laptop->unstable_trials, std::nullopt);
  EXPECT_EQ(laptop->pool_size, std::nullopt);
  EXPECT_EQ(laptop->best_trials, std::nullopt);
  EXPECT_EQ(read_summary(root + "/results"), std::nullopt) << "no summary.json there";
}

TEST(Summary, BadInputNamesTheFileTheLineAndTheKey) {
  EXPECT_EQ(input_error_of([] {
              parse_summary("{\n\"status\": \"running\",\n\"seed\" 2}", "b.json");
            }).substr(0, 24),
            "b.json:3: not valid JSON");
  EXPECT_THAT(input_error_of([] { parse_summary("{\"status\": \"fin", "t.json"); }),
              HasSubstr("t.json:1: not valid JSON"));
  EXPECT_EQ(input_error_of([] { parse_summary("[1]", "a.json"); }),
            "a.json: expected a JSON object { ... }");
  const std::string good = format_summary(full_summary());
  const auto with = [&](const std::string& key, const std::string& value) {
    const std::size_t at = good.find("\"" + key + "\": ");
    const std::size_t from = at + key.size() + 4;
    const std::size_t end = good.find('\n', from);
    return good.substr(0, from) + value + (good[end - 1] == ',' ? "," : "") + good.substr(end);
  };
  const auto error = [&](const std::string& text) {
    return input_error_of([&] { parse_summary(text, "summary.json"); });
  };
  EXPECT_EQ(error(with("status", "\"done\"")),
            "summary.json: key \"status\" must be running, stopped or finished, not \"done\"");
  EXPECT_EQ(error(with("seed", "1.5")),
            "summary.json: key \"seed\" must be an integer from 0 to 18446744073709551615, not "
            "1.5");
  EXPECT_THAT(error(with("seed", "-1")), HasSubstr("key \"seed\" must be an integer"));
  EXPECT_THAT(error(with("seed", "18446744073709551616")), HasSubstr("key \"seed\""));
  EXPECT_EQ(error(with("stage", "3")),
            "summary.json: key \"stage\" must be an integer from 1 to 2, not 3");
  EXPECT_THAT(error(with("generation", "5000000000")), HasSubstr("key \"generation\""));
  EXPECT_THAT(error(with("best_fitness", "\"x\"")),
              HasSubstr("key \"best_fitness\" must be a number, not \"x\""));
  EXPECT_THAT(error(with("reached_target", "1")), HasSubstr("must be true or false, not 1"));
  EXPECT_THAT(error(with("best_scene", "\"maze\"")), HasSubstr("must be plain or corridor"));
  for (const char* seeds : {"[]", "[1.5]", "[-1]", "[\"x\"]", "3"})
    EXPECT_THAT(error(with("best_trial_seeds", seeds)), HasSubstr("key \"best_trial_seeds\""))
        << seeds;
  for (const char* bad : {"-1", "\"big\""})
    EXPECT_THAT(error(with("master_peak_rss_mib", bad)),
                HasSubstr("key \"master_peak_rss_mib\" must be a number, 0 or more"))
        << bad;
  for (const char* bad : {"3", "[-1, 2, 3]", "[\"x\", 2, 3]"})
    EXPECT_THAT(error(with("worker_cpu_seconds", bad)),
                HasSubstr("key \"worker_cpu_seconds\" must be a list of numbers (0 or more) or "
                          "nulls"))
        << bad;
  EXPECT_THAT(error(with("worker_cpu_seconds", "[1, 2]")),
              HasSubstr("must list the same worker ranks, not 3 and 2 values"));
  EXPECT_EQ(error("{\"status\": \"running\"}"),
            "summary.json: key \"approach\" must be an approach name (canonical, seeding, gt) (it "
            "is missing)");
  // The best genome's trials come together.
  RunSummary partial = full_summary();
  partial.best_trials.reset();
  std::string text = format_summary(partial);
  text.insert(text.size() - 3, ",\n  \"best_generation\": 3");
  EXPECT_THAT(error(text), HasSubstr("key \"best_stage\""));
  text = format_summary(full_summary());
  text.insert(text.size() - 3, ",\n  \"colour\": \"red\"");
  EXPECT_THAT(error(text), HasSubstr("unknown key \"colour\""));
}

TEST(Summary, IncidentTotalsAreSetTogether) {
  RunSummary s;
  set_incidents(s, Incidents{1, 2, 3, 4});
  EXPECT_EQ(s.unstable_trials, 1u);
  EXPECT_EQ(s.mutation_give_ups, 4u);
  set_incidents(s, std::nullopt);
  EXPECT_EQ(s.unstable_trials, std::nullopt);
  EXPECT_EQ(s.crossover_give_ups, std::nullopt);
}

TEST(RunStatusNames, RoundTrip) {
  for (RunStatus s : {RunStatus::Running, RunStatus::Stopped, RunStatus::Finished})
    EXPECT_EQ(run_status_from_name(name(s)), s);
  EXPECT_EQ(run_status_from_name("failed"), std::nullopt);
}

class SummaryFile : public testing::ScratchDirTest {};

TEST_F(SummaryFile, IsReadBackAsWritten) {
  EXPECT_EQ(read_summary(dir_), std::nullopt);
  const RunSummary s = full_summary();
  write_summary(dir_, s);
  EXPECT_EQ(read_summary(dir_), s);
}

}  // namespace
}  // namespace snakebot
