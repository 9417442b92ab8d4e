// The run folder's files: each written and read back equal (every field: the types compare with
// a defaulted operator==), the committed results of older snakebots still read, and bad input
// named by file, line and key.
#include "common/run_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/checkpoint.hpp"
#include "common/config_reader.hpp"
#include "common/errors.hpp"
#include "common/genome_xml.hpp"
#include "common/text_file.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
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

std::vector<StatsRow> some_rows() {
  return {StatsRow{Stage::Locomotion, 0, 50, 50, 23.210326320074568, 2.1793861086579605, 0,
                   4.683669779388207, 9.03, Terrain::Smooth, 4.666, Incidents{0, 0, 0, 0},
                   GenerationFigures{50, 50, 0, 48, 3.79}},
          StatsRow{Stage::Sensing, 7, 400, 390, 0.1 + 0.2, 1.0 / 3.0, 2, 3, 4, Terrain::Rough, 1e6,
                   Incidents{1, 2, 3, UINT64_MAX},
                   GenerationFigures{50, 40, 1.0 / 7.0, UINT64_MAX, 0.1 + 0.7}},
          // A row of a snakebot before the figures, resumed by this one.
          StatsRow{Stage::Sensing, 9, 500, 490, 120, 60, 50, 10, 30, Terrain::Rough, 13.5,
                   Incidents{0, 1, 0, 0}},
          // A row of an older snakebot: no incidents, no figures.
          StatsRow{Stage::Sensing, 8, 450, 440, 120, 60, 50, 10, 30, Terrain::Rough, 12.5,
                   std::nullopt}};
}

TEST(StatsCsv, RoundTripsEveryRow) {
  const std::vector<StatsRow> rows = some_rows();
  const std::string text = format_stats_csv(rows);
  EXPECT_EQ(text.substr(0, text.find('\n')), kStatsHeader);
  EXPECT_EQ(parse_stats_csv(text, "stats.csv"), rows) << text;
  EXPECT_THAT(text, HasSubstr("\n2,7,400,390,0.30000000000000004,0.3333333333333333,2,3,4,1,"
                              "1e+06,1,2,3,18446744073709551615,50,40,0.14285714285714285,"
                              "18446744073709551615,0.7999999999999999\n"));
  EXPECT_THAT(text, HasSubstr("\n2,8,450,440,120,60,50,10,30,1,12.5,,,,,,,,,\n"));
  EXPECT_THAT(text, HasSubstr("\n2,9,500,490,120,60,50,10,30,1,13.5,0,1,0,0,,,,,\n"));
  // Rows without the header (a checkpoint's copy), of any of the three column counts.
  std::string lines;
  for (const StatsRow& r : rows)
    lines += format_stats_row(r);
  EXPECT_EQ(parse_stats_rows(lines, "cp"), rows);
  EXPECT_EQ(parse_stats_rows("2,8,450,440,120,60,50,10,30,1,12.5\n", "cp"),
            std::vector<StatsRow>{rows[3]});
  EXPECT_EQ(parse_stats_rows("2,9,500,490,120,60,50,10,30,1,13.5,0,1,0,0\n", "cp"),
            std::vector<StatsRow>{rows[2]});
  EXPECT_TRUE(parse_stats_rows("", "cp").empty());
}

// A stats.csv of the snakebot before the figures (header and rows of 15 columns) is still read.
TEST(StatsCsv, ReadsTheHeaderBeforeTheFigures) {
  const std::vector<StatsRow> rows = parse_stats_csv(
      std::string(kStatsHeaderWithoutFigures) + "\n2,9,500,490,120,60,50,10,30,1,13.5,0,1,0,0\n",
      "stats.csv");
  EXPECT_EQ(rows, std::vector<StatsRow>{some_rows()[2]});
}

TEST(StatsCsv, TotalIncidentsNeedEveryRow) {
  std::vector<StatsRow> rows = some_rows();
  EXPECT_EQ(total_incidents(rows), std::nullopt);
  rows.pop_back();
  EXPECT_EQ(total_incidents(rows), (Incidents{1, 3, 3, UINT64_MAX}));
  EXPECT_EQ(total_incidents({}), Incidents{});
}

// The committed results have the headers of older snakebots: without the incident columns, or
// without the generation's figures.
TEST(StatsCsv, ReadsTheCommittedResults) {
  const std::string root = SNAKEBOT_SOURCE_DIR;
  const std::vector<StatsRow> mid = read_stats(root + "/results/mid/gt/run-00");
  ASSERT_EQ(mid.size(), 40u);
  EXPECT_EQ(mid[0], (StatsRow{Stage::Locomotion, 0, 50, 50, 23.210326320074568, 2.1793861086579605,
                              0, 4.683669779388207, 9.03, Terrain::Smooth, 4.666, std::nullopt}));
  const std::vector<StatsRow> laptop = read_stats(root + "/results/laptop/n1/gt/run-00");
  ASSERT_EQ(laptop.size(), 20u);
  EXPECT_EQ(laptop[0].mean_tree_size, 9.7833333333333332);
  EXPECT_EQ(laptop.back().stage, Stage::Sensing);
  // Later ones have the incidents, and none has the generation's own figures.
  const std::vector<StatsRow> pool = read_stats(root + "/results/mid-pool-s8/gt/run-00");
  ASSERT_FALSE(pool.empty());
  EXPECT_TRUE(pool[0].incidents.has_value());
  EXPECT_FALSE(pool[0].figures.has_value());
  EXPECT_FALSE(mid[0].figures.has_value());
}

TEST(StatsCsv, BadInputNamesTheLineAndTheColumn) {
  const std::string header = std::string(kStatsHeader) + "\n";
  const auto error = [](const std::string& text) {
    return input_error_of([&] { parse_stats_csv(text, "stats.csv"); });
  };
  EXPECT_THAT(error(""), HasSubstr("stats.csv:1: empty file"));
  EXPECT_THAT(error("stage,generation,best\n2,0,1\n"),
              HasSubstr("stats.csv:1: the header must be"));
  const std::string row = "2,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n";
  EXPECT_EQ(error(header + row + "2,1,10,10,abc,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n"),
            "stats.csv:3: column \"best\" must be a number, not \"abc\"");
  EXPECT_EQ(error(header + "3,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n"),
            "stats.csv:2: column \"stage\" must be 1 or 2 (the stage), not \"3\"");
  EXPECT_THAT(error(header + "2,0,10,10,5,4,3,2,1,2,0.5,0,0,0,0,10,10,1,9,3.5\n"),
              HasSubstr("column \"rough\" must be 0 (smooth terrain) or 1 (rough)"));
  EXPECT_THAT(error(header + "2,-1,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n"),
              HasSubstr("column \"generation\""));
  EXPECT_THAT(error(header + "2,0,10,10,5,4,3,2,1,0,0.5,1,,,,10,10,1,9,3.5\n"),
              HasSubstr("column \"escaped_trials\" must be a count >= 0 (all four"));
  EXPECT_EQ(error(header + "2,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,,1,9,3.5\n"),
            "stats.csv:2: column \"generation_simulations\" must be a count >= 0 (all five cells "
            "empty for a row of an older snakebot), not \"\"");
  EXPECT_EQ(error(header + "2,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,x,9,3.5\n"),
            "stats.csv:2: column \"worst\" must be a number, not \"x\"");
  EXPECT_EQ(error(header + "2,0,10\n"), "stats.csv:2: expected 20 columns, found 3");
  EXPECT_EQ(error(std::string(kStatsHeaderWithoutIncidents) + "\n" + row),
            "stats.csv:2: expected 11 columns, found 20");
  EXPECT_EQ(error(std::string(kStatsHeaderWithoutFigures) + "\n" + row),
            "stats.csv:2: expected 15 columns, found 20");
}

class RunFolderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("snakebot-run-folder-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunFolderFiles, EachFileIsReadBackAsWritten) {
  const RunSummary s = full_summary();
  write_summary(dir_, s);
  EXPECT_EQ(read_summary(dir_), s);
  write_stats(dir_, some_rows());
  EXPECT_EQ(read_stats(dir_), some_rows());
  const std::string config = "# effective\n[gp]\npopulation_size = 7\n";
  write_config_toml(dir_, config);
  EXPECT_EQ(read_text_file((dir_ / kConfigFile).string()), config);
  EXPECT_EQ(read_config_toml(dir_)["gp"]["population_size"].value<int>(), 7);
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

  const RunFolder run = read_run_folder(dir_, "gt", 3);
  EXPECT_EQ(run.summary, s);
  EXPECT_EQ(run.rows, some_rows());
  EXPECT_EQ(run.population, 7);
  EXPECT_EQ(run.problem, "");
  EXPECT_EQ(run.status_label(), "stopped");
  EXPECT_FALSE(run.finished());
  EXPECT_TRUE(is_run_folder(dir_));
}

TEST_F(RunFolderFiles, ADamagedFolderIsRecordedNotThrown) {
  EXPECT_FALSE(is_run_folder(dir_));
  EXPECT_EQ(read_run_folder(dir_).status_label(), "no summary");
  testing::spit(dir_ / kSummaryFile, "{\"status\": ");
  const RunFolder broken = read_run_folder(dir_);
  EXPECT_EQ(broken.status_label(), "unreadable");
  EXPECT_THAT(broken.problem, HasSubstr("summary.json:1: not valid JSON"));
  RunSummary finished;
  finished.status = RunStatus::Finished;
  write_summary(dir_, finished);
  const RunFolder no_stats = read_run_folder(dir_);
  EXPECT_FALSE(no_stats.finished());
  EXPECT_THAT(no_stats.problem, HasSubstr("stats.csv: missing"));
  write_stats(dir_, {});
  testing::spit(dir_ / kConfigFile, "[gp]\npopulation_size = \"many\"\n");
  EXPECT_THAT(read_run_folder(dir_).problem,
              HasSubstr("config.toml:2: gp.population_size must be an integer >= 1"));
  testing::spit(dir_ / kConfigFile, "[gp]\n");
  const RunFolder fine = read_run_folder(dir_);
  EXPECT_TRUE(fine.finished());
  EXPECT_EQ(fine.population, std::nullopt);
}

TEST_F(RunFolderFiles, TheExperimentFolderLayout) {
  EXPECT_EQ(run_folder_name(7), "run-07");
  EXPECT_EQ(run_folder_name(123), "run-123");
  EXPECT_EQ(run_folder_path("exp", "gt-literal", 2), fs::path("exp/gt-literal/run-02"));
  EXPECT_EQ(run_folder_index("run-07"), 7);
  for (const char* bad : {"run-", "run-x1", "run--1", "run-+1", "run-1a", "RUN-01", "run_01"})
    EXPECT_EQ(run_folder_index(bad), std::nullopt) << bad;

  EXPECT_FALSE(is_experiment_folder(dir_));
  EXPECT_THAT(input_error_of([&] { read_experiment_folder(dir_); }), HasSubstr("no run folders"));
  RunSummary s;
  s.status = RunStatus::Finished;
  for (const auto& [arm, run] : std::vector<std::pair<std::string, int>>{
           {"zeta", 0}, {"gt", 1}, {"gt", 0}, {"canonical", 10}, {"canonical", 9}}) {
    fs::create_directories(run_folder_path(dir_, arm, run));
    write_summary(run_folder_path(dir_, arm, run), s);
    write_stats(run_folder_path(dir_, arm, run), {});
  }
  fs::create_directories(dir_ / "report" / "run-00");  // the report's folder is not an arm
  fs::create_directories(dir_ / "gt" / "notes");
  EXPECT_TRUE(is_experiment_folder(dir_));
  std::vector<std::string> order;
  for (const RunFolderPlace& p : list_run_folders(dir_))
    order.push_back(p.arm + "/" + std::to_string(p.index));
  EXPECT_EQ(order,
            (std::vector<std::string>{"canonical/9", "canonical/10", "gt/0", "gt/1", "zeta/0"}));
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ASSERT_EQ(ex.arms.size(), 3u);
  EXPECT_EQ(ex.arms[1].name, "gt");
  ASSERT_EQ(ex.arms[1].runs.size(), 2u);
  EXPECT_EQ(ex.arms[1].runs[1].index, 1);
  EXPECT_EQ(ex.arms[1].runs[1].arm, "gt");
  EXPECT_TRUE(ex.arms[1].runs[1].finished());
}

// One process at a time: a second lock is refused naming the holder; the kernel releases the
// lock when its holder ends, also by SIGKILL.
TEST_F(RunFolderFiles, TheLockAdmitsOneProcessAndDiesWithIt) {
  {
    const RunFolderLock first(dir_);
    const std::string e = input_error_of([&] { RunFolderLock second(dir_); });
    EXPECT_THAT(e, HasSubstr(dir_.string() + ": in use by snakebot process " +
                             std::to_string(::getpid()) + " on "));
    EXPECT_THAT(e, HasSubstr("kill -TERM " + std::to_string(::getpid())));
  }
  { const RunFolderLock again(dir_); }
  // A child takes the lock and is killed while holding it.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const RunFolderLock held(dir_);
    if (::write(ready[1], "x", 1) != 1) _exit(1);
    ::pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_THAT(input_error_of([&] { RunFolderLock busy(dir_); }),
              HasSubstr("in use by snakebot process " + std::to_string(child)));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(input_error_of([&] { RunFolderLock free(dir_); }), "");
  ::close(ready[0]);
  ::close(ready[1]);
}

// A live holder is refused at once: with a wait of an hour for an exiting one, nothing is said
// and the refusal comes (a wait would hang the test until CTest's timeout).
TEST_F(RunFolderFiles, ALiveHolderIsRefusedAtOnceSayingNothing) {
  const RunFolderLock first(dir_);
  std::FILE* say = std::tmpfile();
  ASSERT_NE(say, nullptr);
  const std::string e = input_error_of([&] { RunFolderLock second(dir_, 3600.0, say); });
  EXPECT_THAT(e, HasSubstr(dir_.string() + ": in use by snakebot process " +
                           std::to_string(::getpid()) + " on "));
  EXPECT_THAT(e, ::testing::Not(HasSubstr("exiting")));
  EXPECT_EQ(std::ftell(say), 0L);
  std::fclose(say);
  EXPECT_FALSE(process_is_exiting(::getpid()));
}

// A process that is gone or a zombie is exiting; one that runs is not.
TEST(ProcessIsExiting, GoneAndZombieAreExitingARunningProcessIsNot) {
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    char c = 0;
    _exit(::read(go[0], &c, 1) == 1 ? 0 : 1);
  }
  EXPECT_FALSE(process_is_exiting(child));
  ASSERT_EQ(::write(go[1], "x", 1), 1);
  // Ended but not reaped: a zombie.
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOWAIT), 0);
  EXPECT_TRUE(process_is_exiting(child));
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  EXPECT_TRUE(process_is_exiting(child));
  ::close(go[0]);
  ::close(go[1]);
}

// The holder the lock file names has ended, but the lock is still held: by a grandchild that
// inherited its descriptor (what a killed process whose files the kernel is still closing
// looks like, made to last). Forks a child that takes the lock, forks that grandchild and
// exits; returns the child's pid (reaped when `reap`, else left a zombie). The grandchild
// writes what it reads from `said_fd` (one line) to `heard_fd` and then exits when
// `release_on_word`, else it exits once `go_fd` is readable.
pid_t dead_holder_with_a_living_lock(const fs::path& dir, bool reap, int said_fd, int heard_fd,
                                     int go_fd, bool release_on_word) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    const RunFolderLock held(dir);
    if (::fork() == 0) {
      // Waits at most 30 s for its fd to be readable, so that a failed test leaves no process
      // behind for long.
      const auto readable = [](int fd) {
        pollfd p{fd, POLLIN, 0};
        return ::poll(&p, 1, 30'000) == 1;
      };
      char c = 0;
      if (release_on_word) {
        std::string line;
        while (readable(said_fd) && ::read(said_fd, &c, 1) == 1 && c != '\n')
          line.push_back(c);
        if (::write(heard_fd, line.data(), line.size()) < 0) _exit(1);
      } else if (!readable(go_fd)) {
        _exit(1);
      }
      // The last descriptor of the lock closes here: it is released.
      _exit(0);
    }
    _exit(::write(ready[1], "x", 1) == 1 ? 0 : 1);
  }
  char c = 0;
  const bool forked = ::read(ready[0], &c, 1) == 1;
  // The child has ended (or is ending): reaped, or a zombie once it has ended.
  siginfo_t info{};
  ::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | (reap ? 0 : WNOWAIT));
  ::close(ready[0]);
  ::close(ready[1]);
  return forked ? child : -1;
}

// The named holder is a zombie, the lock is released once the waiter has said it waits: taken,
// having said so once.
TEST_F(RunFolderFiles, AnExitingHoldersLockIsWaitedForAndTaken) {
  int said[2];
  int heard[2];
  ASSERT_EQ(::pipe(said), 0);
  ASSERT_EQ(::pipe(heard), 0);
  const pid_t child = dead_holder_with_a_living_lock(dir_, false, said[0], heard[1], -1, true);
  // The grandchild's end only: its exit ends the read below.
  ::close(heard[1]);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(process_is_exiting(child));
  std::FILE* say = ::fdopen(said[1], "w");
  ASSERT_NE(say, nullptr);
  EXPECT_EQ(input_error_of([&] { RunFolderLock lock(dir_, 60.0, say); }), "");
  std::fclose(say);
  std::string message(200, '\0');
  const ssize_t n = ::read(heard[0], message.data(), message.size());
  ASSERT_GT(n, 0);
  message.resize(static_cast<std::size_t>(n));
  EXPECT_THAT(message, HasSubstr("waiting for process " + std::to_string(child) + " to release " +
                                 dir_.string() + " (it is exiting; at most 60 s)"));
  ::waitpid(child, nullptr, 0);
  ::close(said[0]);
  ::close(heard[0]);
}

// The named holder is gone and the lock is never released: refused after the wait, naming the
// holder and the wait; said once. A holder named on another host is live: refused at once.
TEST_F(RunFolderFiles, AnExitingHolderThatKeepsTheLockIsRefusedAfterTheWait) {
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = dead_holder_with_a_living_lock(dir_, true, -1, -1, go[0], false);
  ASSERT_GT(child, 0);
  std::FILE* say = std::tmpfile();
  ASSERT_NE(say, nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = input_error_of([&] { RunFolderLock lock(dir_, 0.3, say); });
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_THAT(e, HasSubstr(dir_.string() + ": in use by snakebot process " + std::to_string(child) +
                           " on "));
  EXPECT_THAT(e, HasSubstr("which is exiting but still held it after 0.3 s of waiting"));
  EXPECT_GE(waited, 0.3);
  std::rewind(say);
  std::string printed(400, '\0');
  printed.resize(std::fread(printed.data(), 1, printed.size(), say));
  EXPECT_EQ(printed, "snakebot: waiting for process " + std::to_string(child) + " to release " +
                         dir_.string() + " (it is exiting; at most 0.3 s)\n");
  // The same dead pid named on another host: taken as live, refused at once, nothing said.
  testing::spit(dir_ / kLockFile, std::to_string(child) + " some-other-host\n");
  std::FILE* quiet = std::tmpfile();
  ASSERT_NE(quiet, nullptr);
  EXPECT_THAT(input_error_of([&] { RunFolderLock lock(dir_, 3600.0, quiet); }),
              HasSubstr("in use by snakebot process " + std::to_string(child) +
                        " on some-other-host (it holds"));
  EXPECT_EQ(std::ftell(quiet), 0L);
  std::fclose(quiet);
  std::fclose(say);
  // Released: the lock is free again (waited for, the file still naming the dead child).
  testing::spit(
      dir_ / kLockFile, std::to_string(child) + " " + [] {
        char host[256] = "?";
        ::gethostname(host, sizeof host - 1);
        return std::string(host);
      }() + "\n");
  ASSERT_EQ(::write(go[1], "x", 1), 1);
  EXPECT_EQ(input_error_of([&] { RunFolderLock lock(dir_, 60.0, nullptr); }), "");
  ::close(go[0]);
  ::close(go[1]);
}

TEST_F(RunFolderFiles, ANewRunGoesOnlyWhereItOverwritesNothingOfTheUsers) {
  const std::string out = "--out " + dir_.string();
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_ / "new"); }), "");
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_); }), "");  // empty
  // A run that never wrote a checkpoint (killed in its first generation) may start again, with
  // the temporary files of its killed writes.
  testing::spit(dir_ / kConfigFile, std::string(kConfigHeader) + "\n[run]\n");
  testing::spit(dir_ / kLogFile, "log\n");
  testing::spit(dir_ / kHallOfFameFile, "<hall_of_fame/>\n");
  testing::spit(dir_ / kLockFile, "");
  testing::spit(dir_ / "stats.csv.tmp.123.4", "partial");
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_); }), "");
  // A user's file beside it.
  testing::spit(dir_ / "notes.txt", "mine\n");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr(out + ": exists and is not a run folder (it holds notes.txt)"));
  fs::remove(dir_ / "notes.txt");
  // A config.toml snakebot did not write.
  testing::spit(dir_ / kConfigFile, "[run]\napproach = \"gt\"\n");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("a config.toml snakebot did not write"));
  // Run files without snakebot's config.toml.
  fs::remove(dir_ / kConfigFile);
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("not a run folder (it holds hall_of_fame.xml, log.txt but no config.toml "
                        "snakebot wrote)"));
  fs::remove(dir_ / kLogFile);
  fs::remove(dir_ / kHallOfFameFile);
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_); }), "");  // lock and temporaries
  // A run to resume.
  testing::spit(dir_ / kPreviousCheckpointFile, "x");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("already holds a run (checkpoint.prev.xml); resume it with snakebot "
                        "evolve --resume " +
                        dir_.string() + " --fallback-previous"));
  testing::spit(dir_ / kCheckpointFile, "x");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("already holds a run (checkpoint.xml)"));
  // Many files are listed by the first three.
  for (int i = 0; i < 5; ++i)
    testing::spit(dir_ / "sub" / ("f" + std::to_string(i)), "");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_ / "sub"); }),
              HasSubstr("(it holds f0, f1, f2 and 2 more)"));
  testing::spit(dir_ / "file", "");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_ / "file"); }),
              HasSubstr("exists and is not a folder"));
}

TEST(RunStatusNames, RoundTrip) {
  for (RunStatus s : {RunStatus::Running, RunStatus::Stopped, RunStatus::Finished})
    EXPECT_EQ(run_status_from_name(name(s)), s);
  EXPECT_EQ(run_status_from_name("failed"), std::nullopt);
  EXPECT_EQ(round_to_milliseconds(1.23449), 1.234);
  EXPECT_EQ(round_to_milliseconds(257.9725001), 257.973);
}

// A config.toml written before issue 21 ran on easy-v1 with the last generation's pool: read
// again it says so; a user's config, or an effective one that names them, is left alone.
TEST(RunFolder, AnEffectiveConfigOfBeforeScenePresetsReadsAsEasyV1) {
  const std::string old_text = std::string(kConfigHeader) + "\n[scene]\nwall_friction = 0.1\n";
  toml::table old = parse_toml_text(old_text, "config.toml");
  complete_legacy_config(old, old_text);
  EXPECT_EQ(old["scene"]["preset"].value<std::string>(), "easy-v1");
  EXPECT_EQ(old["run"]["pool_from"].value<std::string>(), "last_generation");
  EXPECT_EQ(old["scene"]["wall_friction"].value<double>(), 0.1);
  const std::string user_text = "[scene]\nwall_friction = 0.1\n";
  toml::table user = parse_toml_text(user_text, "mine.toml");
  complete_legacy_config(user, user_text);
  EXPECT_FALSE(user["scene"]["preset"]);
  EXPECT_FALSE(user["run"]);
  const std::string new_text = std::string(kConfigHeader) +
                               "\n[run]\npool_from = 'hall_of_fame'\n[scene]\npreset = 'paper'\n";
  toml::table now = parse_toml_text(new_text, "config.toml");
  complete_legacy_config(now, new_text);
  EXPECT_EQ(now["scene"]["preset"].value<std::string>(), "paper");
  EXPECT_EQ(now["run"]["pool_from"].value<std::string>(), "hall_of_fame");
}

}  // namespace
}  // namespace snakebot
