// `snakebot eval` on a pool file (every genome, in file order, each as the same genome evaluated
// alone, or one of them with --genome K), on a run's hall of fame (each genome re-run in the
// trials that scored it gives back its recorded fitness) and `snakebot eval --run DIR` (the
// same for a run's best genome), with their errors (exit 2); `snakebot eval` of one genome gives
// the bits of the same trial run in this process, and its own errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/genome/genome_xml.hpp"
#include "common/run/best_files.hpp"
#include "common/run/hall_of_fame.hpp"
#include "common/run/run_summary.hpp"
#include "run_helpers.hpp"
#include "worker/ode_fixture.hpp"
#include "worker/trial.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/";
const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";

// Parsed keeping the order of the keys, which eval's JSON fixes.
using Json = nlohmann::ordered_json;

// The one JSON object `eval --json` printed, on one line.
Json eval_json(const CommandResult& r) {
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  return Json::parse(r.output);
}

// The keys of a JSON object, in order, separated by spaces.
std::string keys(const Json& object) {
  std::string out;
  for (const auto& [key, value] : object.items()) {
    if (!out.empty()) out += ' ';
    out += key;
  }
  return out;
}

// The keys of one trial in every JSON form.
const std::string kTrialKeys =
    "trial_seed fitness progress_m distance_m peak_progress_m peak_height_m sensor_activations "
    "control_steps simulated_s status message exit_time_s pose_hash";

// The text between `from` and the next `to` in `text` ("" if absent).
std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t a = text.find(from);
  if (a == std::string::npos) return "";
  const std::size_t b = text.find(to, a + from.size());
  return text.substr(a + from.size(), b == std::string::npos ? b : b - a - from.size());
}

TEST(EvalPool, EveryGenomeInFileOrderAsIfEvaluatedAlone) {
  const std::string dir = scratch_dir("eval_pool");
  const std::vector<std::string> names = {"sidewinder.xml", "stage2-sensing.xml", "example.xml"};
  std::vector<Genome> genomes;
  for (const std::string& n : names) {
    genomes.push_back(read_genome_file(kGenomes + n, GenomeRules{Sensing::On, TreeLimits{}}));
    write_genome_file(dir + "/" + n, genomes.back());
  }
  const std::vector<double> recorded = {3.5, 0.25, 1};
  write_genomes_file(dir + "/pool.xml", genomes, &recorded);
  const std::string config = dir + "/short.toml";
  std::ofstream(config) << "[physics]\ntrial_duration_s = 1.0\n";
  const std::string options =
      " --scene corridor --rough --map-seed 3 --trial-seed 5 --trials 2 --config " + config;

  const CommandResult pool =
      run_command(snakebot_command("eval " + dir + "/pool.xml --json" + options));
  ASSERT_EQ(pool.exit_code, 0) << pool.output;
  const Json pooled = eval_json(pool);
  EXPECT_EQ(keys(pooled), "pool scene terrain map_seed genomes");
  EXPECT_EQ(pooled["pool"], dir + "/pool.xml");
  EXPECT_EQ(pooled["scene"], "corridor");
  EXPECT_EQ(pooled["terrain"], "rough");
  EXPECT_EQ(pooled["map_seed"], 3);
  const Json& entries = pooled["genomes"];
  ASSERT_EQ(entries.size(), 3u) << pool.output;
  for (std::size_t g = 0; g < entries.size(); ++g) {
    EXPECT_EQ(keys(entries[g]),
              "index label recorded_fitness trials fitness_mean fitness_min fitness_sd");
    EXPECT_EQ(entries[g]["index"], g);
    EXPECT_EQ(entries[g]["recorded_fitness"].get<double>(), recorded[g]);
    ASSERT_EQ(entries[g]["trials"].size(), 2u);
    EXPECT_EQ(keys(entries[g]["trials"][0]), kTrialKeys);
    EXPECT_EQ(entries[g]["trials"][1]["trial_seed"], 6);
  }
  const CommandResult text = run_command(snakebot_command("eval " + dir + "/pool.xml" + options));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr(dir + "/pool.xml: 3 genomes in the corridor (rough terrain, "
                                           "map seed 3), 2 trials each (trial seeds 5..6)\n"));
  for (std::size_t g = 0; g < names.size(); ++g) {
    const CommandResult alone =
        run_command(snakebot_command("eval " + dir + "/" + names[g] + " --json" + options));
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    const Json single = eval_json(alone);
    EXPECT_EQ(single["fitness_mean"].get<double>(), entries[g]["fitness_mean"].get<double>())
        << names[g];
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_EQ(single["trials"][k]["pose_hash"], entries[g]["trials"][k]["pose_hash"])
          << names[g] << " trial " << k;
    // One line per genome, with the mean the genome alone prints.
    const CommandResult alone_text =
        run_command(snakebot_command("eval " + dir + "/" + names[g] + options));
    const std::string mean = between(alone_text.output, "fitness over 2 trials: mean ", "  ");
    ASSERT_FALSE(mean.empty()) << alone_text.output;
    EXPECT_THAT(text.output,
                HasSubstr("genome " + std::to_string(g) + " (0..2): mean " + mean + "  min "))
        << text.output;
  }
  EXPECT_THAT(text.output, HasSubstr("recorded 0.25"));
  // --genome K: that genome's line alone, as in the whole pool's output.
  const CommandResult one =
      run_command(snakebot_command("eval " + dir + "/pool.xml --genome 1" + options));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_THAT(one.output, HasSubstr(dir + "/pool.xml: genome 1 (0..2) in the corridor"));
  const std::string line = between(text.output, "genome 1 (0..2): ", "\n");
  ASSERT_FALSE(line.empty());
  EXPECT_THAT(one.output, HasSubstr("genome 1 (0..2): " + line + "\n"));
  EXPECT_EQ(one.output.find("genome 0 (0..2)"), std::string::npos) << one.output;
  const CommandResult out =
      run_command(snakebot_command("eval " + dir + "/pool.xml --genome 3" + options));
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_THAT(out.output, HasSubstr("--genome 3: " + dir + "/pool.xml holds 3 genomes, 0..2"));
}

TEST(EvalPool, EmptyPoolsAndTrajectoriesOfPoolsAreRefused) {
  const std::string dir = scratch_dir("eval_pool_errors");
  std::ofstream(dir + "/empty.xml") << "<genomes version=\"1\"/>\n";
  const CommandResult empty = run_command(snakebot_command("eval " + dir + "/empty.xml"));
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_THAT(empty.output, HasSubstr("empty.xml: the pool holds no genome"));
  const CommandResult trajectory = run_command(
      snakebot_command("eval " + kGenomes + "pool-example.xml --trajectory " + dir + "/t.csv"));
  EXPECT_EQ(trajectory.exit_code, 2) << trajectory.output;
  EXPECT_THAT(trajectory.output, HasSubstr("--trajectory records one trial of one genome"));
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
  std::ofstream(dir + "/bad.xml")
      << "<genomes version=\"1\">\n  <genome><lrf/></genome>\n</genomes>\n";
  const CommandResult bad = run_command(snakebot_command("eval " + dir + "/bad.xml"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("bad.xml:2"));
}

// A smoke run with 3 trials per genome, combined by their median: the re-run gives back every
// digit of the recorded best fitness.
// A config, a run folder or an experiment folder given as the genome file: what to give instead,
// for eval (which has --run) and show (which has not).
TEST(EvalInput, AConfigOrAFolderGivenAsTheGenomeSaysWhatToGive) {
  const std::string dir = scratch_dir("eval_input");
  const CommandResult toml = run_command(snakebot_command("eval " + kSmoke));
  EXPECT_EQ(toml.exit_code, 2) << toml.output;
  EXPECT_EQ(toml.output, "snakebot: error: " + kSmoke +
                             " is TOML (a config), not a genome file: give a genome (<genome> "
                             "XML), a pool (<genomes>) or a run's hall_of_fame.xml; a config goes "
                             "with --config\n");
  const std::string run = dir + "/exp/gt/run-00";
  fs::create_directories(run);
  fs::copy_file(kSmoke, run + "/config.toml");
  fs::copy_file(kGenomes + "sidewinder.xml", run + "/best.xml");
  const CommandResult eval_run = run_command(snakebot_command("eval " + run));
  EXPECT_EQ(eval_run.exit_code, 2) << eval_run.output;
  EXPECT_EQ(eval_run.output, "snakebot: error: " + run +
                                 " is a run folder, not a genome file: --run " + run +
                                 " re-runs its best genome in the trial(s) that scored it; or give "
                                 "one of its files, " +
                                 run + "/best.xml\n");
  const CommandResult show_run = run_command(snakebot_command("show " + run));
  EXPECT_EQ(show_run.exit_code, 2) << show_run.output;
  EXPECT_THAT(show_run.output, HasSubstr(run +
                                         " is a run folder, not a genome file: give one of "
                                         "its files, " +
                                         run + "/best.xml\n"));
  const CommandResult eval_exp = run_command(snakebot_command("eval " + dir + "/exp"));
  EXPECT_EQ(eval_exp.exit_code, 2) << eval_exp.output;
  EXPECT_THAT(eval_exp.output, HasSubstr(dir +
                                         "/exp is an experiment folder, not a genome file: "
                                         "give one of its runs, e.g. --run " +
                                         run + "\n"));
  const CommandResult show_exp = run_command(snakebot_command("show " + dir + "/exp"));
  EXPECT_THAT(show_exp.output, HasSubstr("e.g. " + run + "/best.xml\n"));
  const CommandResult folder = run_command(snakebot_command("eval " + dir + "/exp/gt"));
  EXPECT_EQ(folder.exit_code, 2) << folder.output;
  EXPECT_THAT(folder.output, HasSubstr(dir + "/exp/gt is a folder, not a genome file\n"));
  fs::remove_all(dir);
}

TEST(EvalRun, RerunsTheBestGenomeInTheTrialsThatScoredIt) {
  const std::string dir = scratch_dir("eval_run");
  const std::string run = dir + "/run";
  const CommandResult evolved =
      run_command(snakebot_command("evolve --config " + kSmoke + " --out " + run +
                                   " --set fitness.trials=3 fitness.aggregate=median"));
  ASSERT_EQ(evolved.exit_code, 0) << evolved.output;
  const std::optional<RunSummary> summary = read_summary(run);
  ASSERT_TRUE(summary.has_value());
  const CommandResult json = run_command(snakebot_command("eval --run " + run + " --json"));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const Json rerun = eval_json(json);
  EXPECT_EQ(keys(rerun),
            "run genome scene terrain map_seed generation aggregate trials recorded_fitness "
            "rerun_fitness identical");
  EXPECT_EQ(rerun["run"], run);
  EXPECT_EQ(rerun["genome"], run + "/best.xml");
  EXPECT_EQ(rerun["trials"].size(), 3u) << json.output;
  EXPECT_EQ(rerun["aggregate"], "median");
  EXPECT_EQ(rerun["scene"], "corridor");
  // Every bit of the double summary.json recorded.
  EXPECT_EQ(rerun["recorded_fitness"].get<double>(), summary->best_fitness);
  EXPECT_EQ(rerun["rerun_fitness"].get<double>(), summary->best_fitness);
  EXPECT_EQ(rerun["identical"], true);

  const CommandResult text = run_command(snakebot_command("eval --run " + run));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr(run + "/best.xml in the corridor ("));
  EXPECT_THAT(text.output, HasSubstr("(median of 3 trials): identical\n"));
}

TEST(EvalRun, FoldersThatAreNotRunsOrHaveNoBestYetAreInputErrors) {
  const std::string dir = scratch_dir("eval_run_errors");
  const CommandResult none = run_command(snakebot_command("eval --run " + dir));
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_THAT(none.output, HasSubstr(dir + ": not a run folder"));
  fs::copy_file(kSmoke, dir + "/config.toml");
  const CommandResult fresh = run_command(snakebot_command("eval --run " + dir));
  EXPECT_EQ(fresh.exit_code, 2) << fresh.output;
  EXPECT_THAT(fresh.output, HasSubstr("no best genome yet"));
  const CommandResult missing = run_command(snakebot_command("eval --run " + dir + "/nothing"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  // The run's own trials: the options that choose other trials are refused.
  const CommandResult trials = run_command(snakebot_command("eval --run " + dir + " --trials 2"));
  EXPECT_EQ(trials.exit_code, 2) << trials.output;
  EXPECT_THAT(trials.output, HasSubstr("--run excludes --trials"));
  const CommandResult both =
      run_command(snakebot_command("eval " + kGenomes + "sidewinder.xml --run " + dir));
  EXPECT_EQ(both.exit_code, 2) << both.output;
  const CommandResult neither = run_command(snakebot_command("eval"));
  EXPECT_EQ(neither.exit_code, 2) << neither.output;
  EXPECT_THAT(neither.output, HasSubstr("needs a GENOME file or --run DIR"));
}

// A smoke run's hall of fame (3 per stage, 2 trials per genome combined by their median): every
// genome re-run in its recorded scene, map and trial seeds gives back its recorded fitness, entry
// 0 is the run's best (what `eval --run` re-runs), and the file's errors are exit 2.
TEST(EvalHallOfFame, EachGenomeReRunsInTheTrialsThatScoredIt) {
  const std::string dir = scratch_dir("eval_hall");
  const std::string run = dir + "/run";
  const CommandResult evolved = run_command(
      snakebot_command("evolve --config " + kSmoke + " --out " + run +
                       " --set fitness.trials=2 fitness.aggregate=median run.hall_of_fame=3"));
  ASSERT_EQ(evolved.exit_code, 0) << evolved.output;
  const std::string file = run + "/hall_of_fame.xml";
  const HallOfFame hall = read_hall_of_fame_file(file);
  ASSERT_EQ(hall.entries.size(), 6u);  // stage 2, then stage 1

  const CommandResult json = run_command(snakebot_command("eval " + file + " --json"));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const Json rerun = eval_json(json);
  EXPECT_EQ(keys(rerun), "hall_of_fame aggregate begins genomes");
  EXPECT_EQ(rerun["hall_of_fame"], file);
  EXPECT_EQ(rerun["aggregate"], "median");
  EXPECT_TRUE(rerun["begins"].is_null());
  const Json& entries = rerun["genomes"];
  ASSERT_EQ(entries.size(), 6u) << json.output;
  EXPECT_EQ(keys(entries[0]),
            "index stage rank generation population_index scene terrain map_seed trials "
            "recorded_fitness rerun_fitness identical");
  for (std::size_t g = 0; g < entries.size(); ++g) {
    const HallOfFameEntry& e = hall.entries[g];
    EXPECT_EQ(entries[g]["index"], g);
    EXPECT_EQ(entries[g]["stage"], g < 3 ? 2 : 1);
    EXPECT_EQ(entries[g]["rank"], g % 3);
    EXPECT_EQ(entries[g]["scene"], g < 3 ? "corridor" : "plain");
    EXPECT_EQ(entries[g]["trials"].size(), 2u);
    EXPECT_EQ(entries[g]["recorded_fitness"].get<double>(), e.fitness) << "genome " << g;
    EXPECT_EQ(entries[g]["rerun_fitness"].get<double>(), e.fitness) << "genome " << g;
    EXPECT_EQ(entries[g]["identical"], true) << "genome " << g;
  }
  // A hall that began late says where.
  std::string late = slurp(file);
  late.replace(late.find("aggregate=\"median\""), 18,
               "aggregate=\"median\" begins_stage=\"1\" begins_generation=\"3\"");
  std::ofstream(run + "/late.xml") << late;
  const CommandResult begun =
      run_command(snakebot_command("eval " + run + "/late.xml --genome 5 --json"));
  ASSERT_EQ(begun.exit_code, 0) << begun.output;
  EXPECT_EQ(eval_json(begun)["begins"], Json::parse(R"({"stage":1,"generation":3})"));

  // Entry 0 is the run's best: the trials and fitness `eval --run` re-runs.
  const CommandResult best = run_command(snakebot_command("eval " + file + " --genome 0"));
  ASSERT_EQ(best.exit_code, 0) << best.output;
  const CommandResult by_run = run_command(snakebot_command("eval --run " + run + " --json"));
  ASSERT_EQ(by_run.exit_code, 0) << by_run.output;
  EXPECT_EQ(eval_json(by_run)["rerun_fitness"].get<double>(), hall.entries[0].fitness);
  EXPECT_THAT(best.output,
              HasSubstr("genome 0 (0..5) of " + file + ": stage 2 rank 0 (0..2), fitness "));
  EXPECT_THAT(best.output, HasSubstr("(hall_of_fame.xml), re-run "));
  EXPECT_THAT(best.output, HasSubstr("(median of 2 trials): identical\n"));
  for (const std::uint64_t seed : hall.entries[0].trial_seeds)
    EXPECT_THAT(best.output, HasSubstr("trial seed " + std::to_string(seed) + ": fitness "));
  const CommandResult stage1 = run_command(snakebot_command("eval " + file + " --genome 4"));
  ASSERT_EQ(stage1.exit_code, 0) << stage1.output;
  EXPECT_THAT(stage1.output, HasSubstr(": stage 1 rank 1 (0..2), "));
  EXPECT_THAT(stage1.output, HasSubstr("on the plain"));
  EXPECT_THAT(stage1.output, HasSubstr("identical\n"));

  // Trial options: the chosen trials instead, as for a pool, with the recorded fitness beside.
  const CommandResult chosen = run_command(snakebot_command(
      "eval " + file + " --genome 1 --scene corridor --trials 2 --config " + run + "/config.toml"));
  ASSERT_EQ(chosen.exit_code, 0) << chosen.output;
  EXPECT_THAT(chosen.output, HasSubstr(file + ": genome 1 (0..5) in the corridor (smooth terrain, "
                                              "map seed 1), 2 trials each (trial seeds 0..1)\n"));
  EXPECT_THAT(chosen.output, HasSubstr("recorded " + format_double(hall.entries[1].fitness)));

  // One trajectory: of one genome only.
  const CommandResult all =
      run_command(snakebot_command("eval " + file + " --trajectory " + dir + "/t.csv"));
  EXPECT_EQ(all.exit_code, 2) << all.output;
  EXPECT_THAT(all.output, HasSubstr("holds 6 genomes; choose one with --genome K"));
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
  const CommandResult traced =
      run_command(snakebot_command("eval " + file + " --genome 2 --trajectory " + dir + "/t.csv"));
  ASSERT_EQ(traced.exit_code, 0) << traced.output;
  EXPECT_GT(slurp(dir + "/t.csv").size(), 1000u);

  // The range, a copy without its run's config.toml beside it, a malformed copy.
  const CommandResult out = run_command(snakebot_command("eval " + file + " --genome 6"));
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_THAT(out.output, HasSubstr("--genome 6: " + file + " holds 6 genomes, 0..5"));
  const std::string copy = dir + "/copy.xml";
  fs::copy_file(file, copy);
  const CommandResult alone = run_command(snakebot_command("eval " + copy + " --genome 0"));
  EXPECT_EQ(alone.exit_code, 2) << alone.output;
  EXPECT_THAT(alone.output, HasSubstr(copy + ": a hall of fame's genomes are re-run with their "
                                             "run's simulation settings, and there is no "
                                             "config.toml beside it: give the run's config with "
                                             "--config RUN/config.toml"));
  const CommandResult configured = run_command(
      snakebot_command("eval " + copy + " --genome 0 --config " + run + "/config.toml"));
  ASSERT_EQ(configured.exit_code, 0) << configured.output;
  EXPECT_THAT(configured.output, HasSubstr("(copy.xml), re-run "));
  EXPECT_THAT(configured.output, HasSubstr("identical\n"));
  std::string text = slurp(file);
  text.replace(text.find("rank=\"2\""), 8, "rank=\"5\"");
  std::ofstream(copy, std::ios::trunc) << text;
  const CommandResult bad = run_command(snakebot_command("eval " + copy));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr(copy + ":"));
  EXPECT_THAT(bad.output, HasSubstr(": <entry> attribute rank=\"5\" is not its place 2"));
}

// `snakebot eval` in a process of its own gives the same bits as the trial run in this one.
class EvalProcessTest : public OdeTest {};

const std::string kSidewinder = kGenomes + "sidewinder.xml";

TEST_F(EvalProcessTest, AnotherProcessGivesTheSameBitsAsThisOne) {
  const std::string config = scratch_dir("eval_bits") + "/short.toml";
  std::ofstream(config) << "[physics]\ntrial_duration_s = 2.0\n";
  const CommandResult r = run_command(
      snakebot_command("eval " + kSidewinder +
                       " --scene corridor --rough --map-seed 4 --trial-seed 9 --trials 2 "
                       "--json --config " +
                       config));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json evaluated = eval_json(r);
  EXPECT_EQ(keys(evaluated),
            "genome scene terrain map_seed trials fitness_mean fitness_min fitness_sd");
  EXPECT_EQ(evaluated["genome"], kSidewinder);
  ASSERT_EQ(evaluated["trials"].size(), 2u) << r.output;
  SimDef def;
  def.physics.trial_duration_s = 2.0;
  TrialRunner runner(def);
  const SceneSpec scene{SceneKind::Corridor, Terrain::Rough, 4};
  const Genome g = read_genome_file(kSidewinder);
  for (std::uint64_t seed : {9u, 10u}) {
    const TrialResult t = runner.run(g, TrialSpec{scene, seed});
    const Json& trial = evaluated["trials"][seed - 9];
    EXPECT_EQ(keys(trial), kTrialKeys);
    char hash[24];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, t.pose_hash);
    EXPECT_EQ(trial["pose_hash"], hash) << "trial seed " << seed;
    EXPECT_EQ(trial["peak_height_m"].get<double>(), t.peak_height_m) << "trial seed " << seed;
    EXPECT_EQ(trial["fitness"].get<double>(), t.fitness) << "trial seed " << seed;
    EXPECT_GE(t.peak_height_m, def.physics.segment_radius_m);
    EXPECT_EQ(trial["trial_seed"], seed);
    EXPECT_EQ(trial["status"], "ok");
  }
  // The summary is the mean and minimum of exactly these trials' fitness.
  const double f9 = runner.run(g, TrialSpec{scene, 9}).fitness;
  const double f10 = runner.run(g, TrialSpec{scene, 10}).fitness;
  EXPECT_EQ(evaluated["fitness_mean"].get<double>(), (f9 + f10) / 2.0);
  EXPECT_EQ(evaluated["fitness_min"].get<double>(), std::min(f9, f10));
  EXPECT_TRUE(evaluated["fitness_sd"].is_number());
}

TEST(EvalCommand, WritesTheTrajectory) {
  const std::string dir = scratch_dir("eval_trajectory");
  const std::string config = dir + "/tiny.toml";
  std::ofstream(config) << "[physics]\ntrial_duration_s = 0.2\n";
  const std::string csv = dir + "/traj.csv";
  const CommandResult r = run_command(
      snakebot_command("eval " + kSidewinder + " --trajectory " + csv + " --config " + config));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("fitness over 1 trial: mean"));
  std::ifstream in(csv);
  int lines = 0;
  for (std::string line; std::getline(in, line);)
    ++lines;
  EXPECT_EQ(lines, 1 + 6);  // header, the start and 5 control steps
}

TEST(EvalCommand, AMalformedGenomeNamesFileAndLineAndExitsWith2) {
  const std::string bad = scratch_dir("eval_malformed") + "/bad.xml";
  std::ofstream(bad) << "<?xml version=\"1.0\"?>\n<genome version=\"2\">\n  <lrf orientation=\"1\" "
                        "range=\"2\" threshold=\"3\"/>\n  <horizontal><sin/></horizontal>\n"
                        "  <vertical><const value=\"0\"/></vertical>\n</genome>\n";
  const CommandResult r = run_command(snakebot_command("eval " + bad));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bad.xml:4"));
}

TEST(EvalCommand, BadOptionsAndConfigsExitWith2) {
  EXPECT_EQ(run_command(snakebot_command("eval " + kSidewinder + " --scene maze")).exit_code, 2);
  EXPECT_EQ(run_command(snakebot_command("eval " + kSidewinder + " --trials 0")).exit_code, 2);
  const std::string config = scratch_dir("eval_typo") + "/typo.toml";
  std::ofstream(config) << "[physics]\nservo_gain = 3\n";
  const CommandResult r =
      run_command(snakebot_command("eval " + kSidewinder + " --config " + config));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("typo.toml:2"));
  EXPECT_THAT(r.output, HasSubstr("physics.servo_gain"));
  EXPECT_EQ(run_command(snakebot_command("eval /nonexistent/genome.xml")).exit_code, 2);
}

}  // namespace
}  // namespace snakebot::testing
