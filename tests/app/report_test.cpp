// `snakebot report` on a real (smoke) experiment: Figure 6 re-runs each approach's best genome in
// the very trial the evolution evaluated it in, so with one trial per genome it reproduces the
// run's best fitness; --figure6-map unseen moves it to unseen map 0; bad options exit 2; under
// mpirun the robustness trials are spread over workers with the same results; the replay pages
// are `snakebot replay --run`'s; `--run DIR` reports one run; the runs are counted against the
// design; the progress line shows on a terminal only, never with --quiet.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/run/run_summary.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSmokeExperiment =
    std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke-experiment.toml";

// The text of `line` between `from` and the next `to` (or its end).
std::string between(const std::string& line, const std::string& from, const std::string& to) {
  const std::size_t a = line.find(from);
  if (a == std::string::npos) return std::string("(no \"" + from + "\")");
  const std::size_t b = line.find(to, a + from.size());
  return line.substr(a + from.size(), b == std::string::npos ? b : b - a - from.size());
}

// Runs the smoke experiment with `set` (run-config overrides) into `out` and checks that each
// approach's Figure 6 trial, re-run by `snakebot eval`, gives back the recorded best fitness
// to the last digit.
void expect_figure6_reproduces_the_best(const std::string& out, const std::string& set) {
  const CommandResult ran = run_command(
      snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out + set, 2));
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const CommandResult r =
      run_command(snakebot_command("report " + out + " --robustness 0 --no-render"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("report: " + out + "/report/report.md (6 finished, 0 unfinished"));
  const std::string md = slurp(out + "/report/report.md");
  EXPECT_FALSE(std::filesystem::exists(out + "/report/robust_values.dat")) << "no robust values";
  EXPECT_THAT(md, Not(HasSubstr("### The robust value of every run")));
  // "- **gt**: gt run-01: fitness 10.5 (ok), map seed 1, trial seed N (its evolution map, rough
  // terrain as at stage-2 generation 1; in evolution 10.5 over 1 trial(s)). ..."
  int captions = 0;
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("- **", 0) != 0) continue;
    ++captions;
    EXPECT_THAT(line, HasSubstr("(its evolution map, "));
    EXPECT_EQ(between(line, ": fitness ", " (ok)"), between(line, "in evolution ", " over 1 trial"))
        << line;
    // All digits: the caption's trial, run by `snakebot eval` with the run's settings, gives the
    // best fitness summary.json recorded, on the map and trial seed summary.json records.
    const std::string approach = between(line, "**", "**");
    const std::string run = between(line, "**: " + approach + " ", ": fitness");
    const std::string dir = out + "/" + approach + "/" + run;
    const std::optional<RunSummary> summary = read_summary(dir);
    ASSERT_TRUE(summary && summary->best_trials) << dir;
    const BestTrials& best = *summary->best_trials;
    const std::string map_seed = between(line, "map seed ", ",");
    const std::string trial_seed = between(line, "trial seed ", " (");
    EXPECT_EQ(map_seed, std::to_string(best.scene.map_seed)) << line;
    ASSERT_EQ(best.trial_seeds.size(), 1u);
    EXPECT_EQ(trial_seed, std::to_string(best.trial_seeds[0])) << line;
    const std::string terrain = between(line, "(its evolution map, ", " terrain");
    EXPECT_EQ(terrain, name(best.scene.terrain)) << line;
    const CommandResult eval = run_command(snakebot_command(
        "eval " + dir + "/best.xml --scene corridor --map-seed " + map_seed + " --json --config " +
        dir + "/config.toml --trial-seed " + trial_seed + (terrain == "rough" ? " --rough" : "")));
    ASSERT_EQ(eval.exit_code, 0) << line << "\n" << eval.output;
    EXPECT_EQ(nlohmann::json::parse(eval.output)["fitness_mean"].get<double>(),
              summary->best_fitness)
        << line << "\n"
        << eval.output;
  }
  EXPECT_EQ(captions, 3) << md;
}

// The Figure 6 captions of the report in `out` on the rough corridor: each on its run's own map,
// never fitness.map_seed (1). Returns how many there are.
int rough_captions_on_their_own_map(const std::string& out) {
  int rough = 0;
  std::istringstream lines(slurp(out + "/report/report.md"));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("- **", 0) != 0 || line.find("rough terrain as at") == std::string::npos)
      continue;
    ++rough;
    EXPECT_NE(between(line, "map seed ", ","), "1") << line;
  }
  return rough;
}

TEST(Report, Figure6ReproducesTheEvolutionFitnessOfEachBestRun) {
  const std::string out = scratch_dir("report_fig6") + "/exp";
  // The default trial policies: fresh trial seeds and map every generation. Rough terrain from
  // generation 0 on, so that every best genome is found on a rough corridor of its own.
  expect_figure6_reproduces_the_best(out, " --set 'set.\"fitness.curriculum\"=\"rough\"'");
  EXPECT_GT(rough_captions_on_their_own_map(out), 0)
      << "some best genome was found on the rough corridor";

  const CommandResult unseen = run_command(
      snakebot_command("report " + out + " --robustness 0 --no-render --figure6-map unseen"));
  ASSERT_EQ(unseen.exit_code, 0) << unseen.output;
  EXPECT_THAT(slurp(out + "/report/report.md"), HasSubstr("(unseen map 0)."));

  const CommandResult bad =
      run_command(snakebot_command("report " + out + " --figure6-map sideways"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--figure6-map: sideways not in {evolution,unseen}"));
}

// Under every trial-seed and map policy the re-run is exact: the trials of the generation that
// found the best genome, on its map.
TEST(Report, Figure6ReproducesTheBestUnderEveryTrialPolicy) {
  const std::string base = scratch_dir("report_fig6_policies");
  expect_figure6_reproduces_the_best(base + "/stage",
                                     " --set 'set.\"fitness.trial_seeds\"=\"stage\"' --set "
                                     "'set.\"fitness.map\"=\"fixed\"'");
  EXPECT_THAT(slurp(base + "/stage/report/report.md"), HasSubstr("(ok), map seed 1, trial seed "));
  expect_figure6_reproduces_the_best(base + "/run",
                                     " --set 'set.\"fitness.map\"=\"run\"' --set "
                                     "'set.\"fitness.curriculum\"=\"rough\"'");
  EXPECT_GT(rough_captions_on_their_own_map(base + "/run"), 0)
      << "some best genome was found on the rough corridor";
}

// Under mpirun the robustness trials go to the workers: the same numbers as on one rank.
TEST(Report, RobustnessUnderMpiMatchesOneRank) {
  const std::string base = scratch_dir("report_mpi");
  const std::string out = base + "/exp";
  const CommandResult ran =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out, 3));
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const std::string args = " --robustness 3 --no-render --no-figure6 --out ";
  const CommandResult one = run_command(snakebot_command("report " + out + args + base + "/r1"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const CommandResult three =
      run_command(snakebot_command("report " + out + args + base + "/r3", 3));
  ASSERT_EQ(three.exit_code, 0) << three.output;
  EXPECT_THAT(three.output, HasSubstr("report: 18 trials on 2 job slot(s)"));
  const std::string trials = slurp(base + "/r1/robustness_trials.csv");
  EXPECT_GT(std::count(trials.begin(), trials.end(), '\n'), 18) << trials;
  EXPECT_EQ(slurp(base + "/r3/robustness_trials.csv"), trials);
  EXPECT_EQ(slurp(base + "/r3/robustness.csv"), slurp(base + "/r1/robustness.csv"));
  // The robust values' figure: its data from the same trials, the section naming its script.
  EXPECT_EQ(slurp(base + "/r3/robust_values.dat"), slurp(base + "/r1/robust_values.dat"));
  EXPECT_THAT(slurp(base + "/r1/report.md"),
              HasSubstr("### The robust value of every run\n\n`robust_values.gp` not rendered: "));
  EXPECT_THAT(slurp(base + "/r1/report.md"), HasSubstr("script `robust_values.gp`"));
  // Table 2's robust rows and the pairwise tests on them come from the same trials.
  EXPECT_EQ(slurp(base + "/r3/table2.csv"), slurp(base + "/r1/table2.csv"));
  EXPECT_EQ(slurp(base + "/r3/pairwise_tests.csv"), slurp(base + "/r1/pairwise_tests.csv"));
  EXPECT_THAT(
      slurp(base + "/r3/report.md"),
      HasSubstr("| Robust value: runs re-run (K unseen trials each) | 2 (K = 3) | 2 (K = 3) "
                "| 2 (K = 3) |"));
  // Either test (seeding and gt are paired when the design shares their stage 1), 2 runs each.
  EXPECT_THAT(slurp(base + "/r3/pairwise_tests.csv"),
              ContainsRegex("\nrobust,seeding,gt,[a-z_]+,2,2,"));
  // By default every best genome is re-run on K = 10 unseen trials.
  const CommandResult k10 = run_command(
      snakebot_command("report " + out + " --no-render --no-figure6 --out " + base + "/r10"));
  ASSERT_EQ(k10.exit_code, 0) << k10.output;
  EXPECT_THAT(k10.output, HasSubstr("robustness: 6 genomes x 10 unseen trials"));
  EXPECT_THAT(slurp(base + "/r10/report.md"), HasSubstr("| 2 (K = 10) | 2 (K = 10) |"));
  // Half of them, maps 5..9, with the tall boxes rearranged.
  EXPECT_THAT(slurp(base + "/r10/report.md"),
              HasSubstr("5 of the 10 maps have their tall boxes rearranged"));
  EXPECT_THAT(slurp(base + "/r10/robustness_trials.csv"), HasSubstr("\ngt,01,9,sides swapped,"));

  const CommandResult missing = run_command(snakebot_command("report " + base + "/none", 3));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  // A folder without run folders (an approach folder, not the experiment's) is bad input.
  // Under mpirun the master's message is printed before MPI ends (every rank fails alike).
  const CommandResult empty = run_command(snakebot_command("report " + out + "/gt", 3));
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_THAT(empty.output, HasSubstr("/gt: no run folders")) << empty.output;
  const CommandResult empty_one = run_command(snakebot_command("report " + out + "/gt"));
  EXPECT_EQ(empty_one.exit_code, 2) << empty_one.output;
}

// The smoke experiment (3 approaches, 2 runs each) run into `out` on two ranks.
void run_smoke_experiment(const std::string& out) {
  const CommandResult ran =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out, 2));
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
}

bool have_gnuplot() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

// Each approach's replay page in the report is the page `snakebot replay --run` writes for that
// run; `report --run` draws one run and writes the same page.
TEST(Report, ReplayPagesAreThoseOfReplayAndOneRunHasItsReport) {
  const std::string base = scratch_dir("report_replays");
  const std::string out = base + "/exp";
  run_smoke_experiment(out);
  const CommandResult r = run_command(snakebot_command("report " + out + " --robustness 0"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = slurp(out + "/report/report.md");
  for (const char* approach : {"canonical", "seeding", "gt"}) {
    const std::string a = approach;
    const std::string page = "replay_" + a + ".html";
    // "- [replay_gt.html](replay_gt.html): gt run-01, its best genome ..."
    const std::string run = between(md, "- [" + page + "](" + page + "): " + a + " ", ",");
    ASSERT_EQ(run.rfind("run-", 0), 0u) << md;
    const CommandResult replay = run_command(snakebot_command(
        "replay --run " + out + "/" + a + "/" + run + " --out " + base + "/" + a + ".html"));
    ASSERT_EQ(replay.exit_code, 0) << replay.output;
    const std::string written = slurp(out + "/report/" + page);
    EXPECT_GT(written.size(), 500000u) << "three.js is inside";
    EXPECT_TRUE(written == slurp(base + "/" + a + ".html")) << page << " differs";
  }
  if (have_gnuplot()) {
    for (const char* f : {"fig5.png", "fig5.pdf", "fig6.png", "fig6.pdf", "fig6_gt.pdf"})
      EXPECT_TRUE(std::filesystem::exists(out + "/report/" + f)) << f;
  }

  // One run: its convergence, trajectory and replay page in DIR/report/.
  const std::string dir = out + "/gt/run-00";
  const CommandResult one = run_command(snakebot_command("report --run " + dir));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_THAT(one.output, HasSubstr("report: " + dir +
                                    "/report/report.md (convergence, trajectory, replay page)"));
  for (const char* f :
       {"report.md", "convergence.gp", "convergence_stage1.dat", "convergence_stage2.dat",
        "trajectory.gp", "trajectory.dat", "trajectory_map.dat", "replay.html"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/report/" + f)) << f;
  if (have_gnuplot()) {
    for (const char* f : {"convergence.png", "convergence.pdf", "trajectory.png", "trajectory.pdf"})
      EXPECT_TRUE(std::filesystem::exists(dir + "/report/" + f)) << f;
  }
  const CommandResult replay =
      run_command(snakebot_command("replay --run " + dir + " --out " + base + "/one.html"));
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_TRUE(slurp(dir + "/report/replay.html") == slurp(base + "/one.html"));
  const std::string run_md = slurp(dir + "/report/report.md");
  EXPECT_THAT(run_md, HasSubstr("# Run report\n\nRun folder: `" + dir + "` (approach gt, seed "));
  EXPECT_THAT(run_md, HasSubstr(": identical. "));
  EXPECT_THAT(run_md, HasSubstr("![Trajectory](trajectory.png)"));

  // A run still in stage 1 has its convergence alone, and says why.
  const std::string early = base + "/early";
  std::filesystem::copy(dir, early, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(early + "/report");
  RunSummary s = *read_summary(early);
  s.stage = Stage::Locomotion;
  write_summary(early, s);
  const CommandResult stage1 =
      run_command(snakebot_command("report --run " + early + " --no-replay"));
  ASSERT_EQ(stage1.exit_code, 0) << stage1.output;
  EXPECT_THAT(stage1.output, HasSubstr("report: " + early + "/report/report.md (convergence)"));
  EXPECT_THAT(stage1.output, HasSubstr("no trajectory: " + early +
                                       ": no corridor-stage best genome yet: the run is in "
                                       "stage 1"));
  EXPECT_FALSE(std::filesystem::exists(early + "/report/trajectory.dat"));
  EXPECT_THAT(slurp(early + "/report/report.md"), HasSubstr("Still in stage 1"));

  // Bad input: exit 2, named.
  const CommandResult experiment = run_command(snakebot_command("report --run " + out));
  EXPECT_EQ(experiment.exit_code, 2) << experiment.output;
  EXPECT_THAT(experiment.output, HasSubstr(out + ": not a run folder"));
  const CommandResult positional = run_command(snakebot_command("report " + dir));
  EXPECT_EQ(positional.exit_code, 2) << positional.output;
  EXPECT_THAT(positional.output, HasSubstr("use `snakebot report --run " + dir + "`"));
  const CommandResult mixed =
      run_command(snakebot_command("report --run " + dir + " --robustness 3"));
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_THAT(mixed.output, HasSubstr("--robustness: applies to an experiment's report"));
  const CommandResult mixed_rearranged =
      run_command(snakebot_command("report --run " + dir + " --rearranged 1"));
  EXPECT_EQ(mixed_rearranged.exit_code, 2) << mixed_rearranged.output;
  EXPECT_THAT(mixed_rearranged.output,
              HasSubstr("--rearranged: applies to an experiment's report"));
  // More rearranged maps than unseen maps, or fewer than none.
  const CommandResult too_many =
      run_command(snakebot_command("report " + out + " --robustness 3 --rearranged 4"));
  EXPECT_EQ(too_many.exit_code, 2) << too_many.output;
  EXPECT_THAT(too_many.output, HasSubstr("--rearranged: 4 is more than the 3 unseen maps"));
  const CommandResult negative =
      run_command(snakebot_command("report " + out + " --rearranged -1"));
  EXPECT_EQ(negative.exit_code, 2) << negative.output;
  EXPECT_THAT(negative.output, HasSubstr("--rearranged"));
  const CommandResult none = run_command(snakebot_command("report"));
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_THAT(none.output, HasSubstr("needs an experiment folder DIR or --run RUN_DIR"));
}

// A partial experiment is counted against its design (experiment.toml): "3 of 6 runs", every arm
// of the design in Table 2, the runs without a folder named; a damaged design file is bad input.
TEST(Report, CountsThePartialExperimentAgainstItsDesign) {
  const std::string out = scratch_dir("report_design") + "/exp";
  run_smoke_experiment(out);
  std::filesystem::remove_all(out + "/seeding");
  std::filesystem::remove_all(out + "/gt/run-01");
  const std::string args = " --robustness 0 --no-figure6 --no-replay --no-render";
  const CommandResult r = run_command(snakebot_command("report " + out + args));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(3 finished, 3 unfinished runs; 3 of the design's 6 have no "
                                  "run folder)"));
  const std::string md = slurp(out + "/report/report.md");
  EXPECT_THAT(md, HasSubstr("**Partial experiment: 3 of 6 runs finished** (the design's 3 arms × "
                            "2 runs, `" +
                            out + "/experiment.toml`)."));
  EXPECT_THAT(md, HasSubstr("- seeding: all 2 runs (no run folder at all)\n- gt: 1 run: run-01\n"));
  EXPECT_THAT(md, HasSubstr("| Statistic | canonical | seeding | gt |"));
  EXPECT_THAT(md,
              HasSubstr("| Finished runs (of the design's) | 2 (of 2) | 0 (of 2) | 1 (of 2) |"));

  // A damaged design: named, exit 2, the report written before it kept.
  spit(out + "/experiment.toml", "[experiment]\nruns = \"two\"\n");
  const CommandResult bad = run_command(snakebot_command("report " + out + args));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr(out + "/experiment.toml"));
  EXPECT_THAT(bad.output, HasSubstr("repair it, or move it out of the folder"));
  EXPECT_EQ(slurp(out + "/report/report.md"), md);
}

// The section "The paper's question" reads the ordering off the pairwise tests: the paper's by
// default, another with --ordering; arms the experiment lacks leave it unread; a malformed
// --ordering is bad input that leaves the report written before it as it was.
TEST(Report, ThePaperQuestionIsReadOffThePairwiseTests) {
  const std::string base = scratch_dir("report_ordering");
  const std::string out = base + "/exp";
  run_smoke_experiment(out);
  const std::string args = " --robustness 0 --no-figure6 --no-replay --no-render --out ";
  const CommandResult r = run_command(snakebot_command("report " + out + args + base + "/r"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = slurp(base + "/r/report.md");
  EXPECT_THAT(md, HasSubstr("## The paper's question: gt > seeding > canonical?\n"));
  EXPECT_THAT(md, HasSubstr("| best-of-run | gt > seeding | Mann–Whitney | 2, 2 | "));
  EXPECT_THAT(md, HasSubstr("| best-of-run | seeding > canonical | Mann–Whitney | 2, 2 | "));
  EXPECT_THAT(md, ContainsRegex("- On the best-of-run: \\*\\*gt > seeding > canonical "
                                "(holds|not shown|contradicted)\\*\\*\\."));
  EXPECT_LT(md.find("## Pairwise tests"), md.find("## The paper's question"));

  const CommandResult other =
      run_command(snakebot_command("report " + out + args + base + "/o --ordering 'seeding > gt'"));
  ASSERT_EQ(other.exit_code, 0) << other.output;
  const std::string omd = slurp(base + "/o/report.md");
  EXPECT_THAT(omd, HasSubstr("## The ordering seeding > gt?\n"));
  EXPECT_THAT(omd, HasSubstr("| best-of-run | seeding > gt | Mann–Whitney | 2, 2 | "));
  const CommandResult absent =
      run_command(snakebot_command("report " + out + args + base + "/o --ordering gt-literal,gt"));
  ASSERT_EQ(absent.exit_code, 0) << absent.output;
  const std::string amd = slurp(base + "/o/report.md");
  EXPECT_THAT(amd, HasSubstr("## The ordering gt-literal > gt?\n\nNot read: no metric has a "
                             "test of every step"));

  const CommandResult bad =
      run_command(snakebot_command("report " + out + args + base + "/o --ordering gt,gt"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("--ordering \"gt,gt\": arm \"gt\" is named twice"));
  EXPECT_EQ(slurp(base + "/o/report.md"), amd);
  const CommandResult run =
      run_command(snakebot_command("report --run " + out + "/gt/run-00 --ordering gt,seeding"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("--ordering: applies to an experiment's report"));
}

// --figure5-x evaluations draws Figure 5 against stats.csv's cumulative evaluations (the data's
// first column and the x label), generations by default; another value is refused by name, and
// it applies to an experiment's report only.
TEST(Report, Figure5AgainstEvaluationsOrGenerations) {
  const std::string base = scratch_dir("report_fig5_x");
  const std::string out = base + "/exp";
  run_smoke_experiment(out);
  const std::string args = " --robustness 0 --no-figure6 --no-replay --no-render --out ";
  const CommandResult e =
      run_command(snakebot_command("report " + out + args + base + "/e --figure5-x evaluations"));
  ASSERT_EQ(e.exit_code, 0) << e.output;
  // The first row of canonical run-00: its cumulative evaluations, the third column of stats.csv.
  std::istringstream stats(slurp(out + "/canonical/run-00/stats.csv"));
  std::string row;
  std::getline(stats, row);
  std::getline(stats, row);
  const std::string evaluations = between(row.substr(row.find(',') + 1), ",", ",");
  std::istringstream data(slurp(base + "/e/fig5_stage2_canonical.dat"));
  std::string header, first;
  std::getline(data, header);
  std::getline(data, first);
  EXPECT_EQ(header.rfind("# evaluations best_so_far_q1 ", 0), 0u) << header;
  EXPECT_EQ(first.substr(0, first.find(' ')), evaluations) << row;
  EXPECT_THAT(slurp(base + "/e/fig5.gp"), HasSubstr("set xlabel 'evaluations"));
  EXPECT_THAT(slurp(base + "/e/report.md"), HasSubstr("Against the cumulative evaluations"));

  const CommandResult g = run_command(snakebot_command("report " + out + args + base + "/g"));
  ASSERT_EQ(g.exit_code, 0) << g.output;
  EXPECT_EQ(slurp(base + "/g/fig5_stage2_canonical.dat").rfind("# generation ", 0), 0u);
  EXPECT_THAT(slurp(base + "/g/fig5.gp"), Not(HasSubstr("set xlabel 'evaluations")));

  const CommandResult bad =
      run_command(snakebot_command("report " + out + args + base + "/b --figure5-x time"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--figure5-x: time not in {generations,evaluations}"));
  const CommandResult run =
      run_command(snakebot_command("report --run " + out + "/gt/run-00 --figure5-x evaluations"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("applies to an experiment's report"));
  const CommandResult help = run_command(snakebot_command("report --help"));
  EXPECT_THAT(help.output, HasSubstr("--figure5-x TEXT:{generations,evaluations}=generations"));
}

// The robustness re-runs show a progress line with the time left on a terminal (here `script`'s
// pseudo-terminal) or with --progress; none through a pipe or with --quiet, which also silences
// the informational lines. The results are the same either way. --figure6-map reads plainly in
// the help.
TEST(Report, ProgressShowsOnATerminalOnlyAndNeverWithQuiet) {
  const std::string base = scratch_dir("report_progress");
  const std::string out = base + "/exp";
  run_smoke_experiment(out);
  const std::string args = " --robustness 3 --no-figure6 --no-replay --no-render --out ";
  const CommandResult piped = run_command(snakebot_command("report " + out + args + base + "/p"));
  ASSERT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_THAT(piped.output, Not(HasSubstr("elapsed")));
  EXPECT_THAT(piped.output, HasSubstr("report: 18 trials on 1 job slot(s)\n"));
  const CommandResult forced =
      run_command(snakebot_command("report " + out + args + base + "/f --progress"));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_THAT(forced.output, HasSubstr("\rreport: robustness: 0 of 18 trials (0%), 0:00 elapsed"));
  EXPECT_THAT(forced.output, HasSubstr("report: robustness: 18 of 18 trials (100%), "));
  EXPECT_THAT(forced.output, HasSubstr(" elapsed, done\033[K\n"));
  EXPECT_EQ(slurp(base + "/f/robustness_trials.csv"), slurp(base + "/p/robustness_trials.csv"));
  const CommandResult both =
      run_command(snakebot_command("report " + out + args + base + "/b --progress --quiet"));
  EXPECT_EQ(both.exit_code, 2) << both.output;

  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no `script`";
  const auto on_a_terminal = [&](const std::string& more) {
    return run_command("script -qec '" + snakebot_command("report " + out + args + more) +
                       "' /dev/null </dev/null");
  };
  const CommandResult tty = on_a_terminal(base + "/t");
  ASSERT_EQ(tty.exit_code, 0) << tty.output;
  EXPECT_THAT(tty.output, HasSubstr("report: robustness: 18 of 18 trials (100%), "));
  EXPECT_THAT(tty.output, HasSubstr("report: robustness: 6 genomes x 3 unseen trials"));
  const CommandResult quiet = on_a_terminal(base + "/q --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_THAT(quiet.output, Not(HasSubstr("elapsed")));
  EXPECT_THAT(quiet.output, Not(HasSubstr("robustness:")));
  EXPECT_THAT(quiet.output, Not(HasSubstr("job slot")));
  EXPECT_THAT(quiet.output, HasSubstr("report: " + base + "/q/report.md (6 finished"));
  EXPECT_EQ(slurp(base + "/q/robustness_trials.csv"), slurp(base + "/p/robustness_trials.csv"));

  const CommandResult help = run_command(snakebot_command("report --help"));
  EXPECT_THAT(help.output, HasSubstr("--figure6-map TEXT:{evolution,unseen}=evolution"));
  EXPECT_THAT(help.output, Not(HasSubstr("ENUM")));
  // Any case, as before.
  const CommandResult upper = run_command(snakebot_command(
      "report " + out + " --robustness 0 --no-replay --no-render --figure6-map Unseen --out " +
      base + "/u"));
  ASSERT_EQ(upper.exit_code, 0) << upper.output;
  EXPECT_THAT(slurp(base + "/u/report.md"), HasSubstr("(unseen map 0)."));
}

}  // namespace
}  // namespace snakebot::testing
