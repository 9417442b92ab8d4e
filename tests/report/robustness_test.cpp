#include "report/robustness.hpp"

#include "common/base/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <set>

#include "common/base/random.hpp"
#include "common/genome/genome_xml.hpp"
#include "report/run_trials.hpp"
#include "worker/in_process_evaluator.hpp"
#include "worker/scene.hpp"

namespace snakebot::report {
namespace {

TEST(Robustness, UnseenTrialsAreDerivedAndDistinct) {
  const auto trials = unseen_trials(5, 4);
  ASSERT_EQ(trials.size(), 4u);
  std::set<std::uint64_t> maps, seeds;
  for (const auto& t : trials) {
    maps.insert(t.map_seed);
    seeds.insert(t.trial_seed);
  }
  EXPECT_EQ(maps.size(), 4u);
  EXPECT_EQ(seeds.size(), 4u);
  EXPECT_EQ(trials[2].map_seed, derive_seed(5, 3, 0, 2, StreamPurpose::MapSeed));
  EXPECT_EQ(trials[2].trial_seed, derive_seed(5, 3, 0, 2, StreamPurpose::TrialSeeds));
  EXPECT_EQ(unseen_trials(5, 4)[3].map_seed, trials[3].map_seed);
  EXPECT_NE(unseen_trials(6, 4)[0].map_seed, trials[0].map_seed);
}

TEST(Robustness, ReevaluatesEveryGenomeOnEveryTrialAndSummarisesPerApproach) {
  std::vector<BestOfRun> genomes(3);
  genomes[0].approach = "gt";
  genomes[1].approach = "canonical";
  genomes[2].approach = "gt";
  genomes[2].genome.lrf.alleles = {1, 2, 3};
  const auto trials = unseen_trials(9, 3);
  // A stand-in simulation: fitness from the genome's first allele and the trial index.
  const std::vector<RobustnessJob> jobs = robustness_jobs(genomes.size(), trials);
  ASSERT_EQ(jobs.size(), 9u) << "one batch of every pair, so that it can be spread over workers";
  EXPECT_EQ(jobs[4].genome, 1u);
  EXPECT_EQ(jobs[4].trial.index, 1);
  std::vector<double> f;
  for (const RobustnessJob& j : jobs)
    f.push_back(90.0 + 10.0 * genomes[j.genome].genome.lrf.alleles[0] + 10.0 * j.trial.index);
  const auto fitness = fitness_by_genome(genomes.size(), trials, f);
  ASSERT_EQ(fitness.size(), 3u);
  EXPECT_EQ(fitness[0], (std::vector<double>{90, 100, 110}));
  EXPECT_EQ(fitness[2], (std::vector<double>{100, 110, 120}));
  const auto rows = robustness_table(genomes, trials, fitness, 100.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].approach, "gt");
  EXPECT_EQ(rows[0].genomes, 2);
  EXPECT_EQ(rows[0].trials, 6);
  EXPECT_DOUBLE_EQ(rows[0].mean, 105.0);
  EXPECT_DOUBLE_EQ(rows[0].min, 90.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_of_worst, 95.0);
  EXPECT_DOUBLE_EQ(rows[0].share_above, 3.0 / 6.0);  // 110, 110, 120
  EXPECT_EQ(rows[1].approach, "canonical");
  EXPECT_DOUBLE_EQ(rows[1].share_above, 1.0 / 3.0);
  const std::string md = robustness_markdown(rows, 100.0);
  // Every trial as evolved: no rearranged mean.
  EXPECT_NE(md.find("| gt | 2 | 6 | 105.0 | 105.0 | – | 90.0 | 95.0 | 50.0% |"), std::string::npos)
      << md;
  EXPECT_NE(robustness_csv(rows).find("\ngt,2,6,105,90,95,0.5,6,105,0,,0,,0,\n"), std::string::npos)
      << robustness_csv(rows);
}

TEST(Robustness, EachRunsRobustValueIsItsMeanOverTheUnseenTrials) {
  std::vector<BestOfRun> genomes(3);
  genomes[0] = {"gt", 4, {}};
  genomes[1] = {"canonical", 0, {}};
  genomes[2] = {"gt", 7, {}};
  // Genome 1 was not re-run (no trial): it has no robust value.
  const std::vector<std::vector<double>> fitness = {{10, 20, 60}, {}, {0.1, 0.2}};
  const std::vector<RunRobustValue> v = robust_values(genomes, fitness);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].approach, "gt");
  EXPECT_EQ(v[0].run, 4);
  EXPECT_EQ(v[0].trials, 3);
  EXPECT_DOUBLE_EQ(v[0].mean, 30.0);
  EXPECT_EQ(v[1].run, 7);
  EXPECT_EQ(v[1].trials, 2);
  EXPECT_EQ(v[1].mean, (0.1 + 0.2) / 2.0);
}

TEST(Robustness, ResultsOfAnotherCountAreAFailure) {
  std::vector<BestOfRun> genomes(2);
  EXPECT_THROW(fitness_by_genome(genomes.size(), unseen_trials(1, 2), std::vector<double>{1}),
               RuntimeFailure);
}

// Three real genomes, the third with the easy-v1 corridor's settings, as a report re-runs them.
struct RealGenomes {
  std::vector<BestOfRun> genomes;
  SimDef paper = default_sim_def();
  SimDef easy = SimDef{PhysicsDef{}, scene_def(ScenePreset::EasyV1), TerminalUnits{}};
  std::vector<const SimDef*> defs;
  RealGenomes() {
    const std::string dir = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/";
    int run = 0;
    for (const char* file : {"sidewinder.xml", "stage2-sensing.xml", "example.xml"})
      genomes.push_back({"gt", run++, read_genome_file(dir + file, best_genome_rules())});
    defs = {&paper, &paper, &easy};
  }
};

// With --rearranged 0 the robust values are those of the report before rearranged maps: these
// are the old rerun_on_unseen_trials()'s results on unseen_trials(11, 4), %.17g.
TEST(Robustness, NoRearrangedTrialGivesTheRobustValuesOfBefore) {
  const std::vector<std::vector<double>> before = {
      {18.800302608402848, 23.611007515459271, 1.7625889870396692, 4.7591998808598905},
      {19.209252265784652, 16.666364628108074, 27.599573376739325, 22.108962893225204},
      {1.5530353162354162, 27.62515923375992, 1.5516962417155975, 21.538834918840312}};
  RealGenomes g;
  InProcessEvaluator here(default_sim_def(), best_genome_rules());
  EXPECT_EQ(rerun_on_unseen_trials(g.genomes, g.defs, unseen_trials(11, 4, 0), here, {}), before);
  // Rearranging the last two leaves the first two trials as they were.
  const auto half = rerun_on_unseen_trials(g.genomes, g.defs, unseen_trials(11, 4, 2), here, {});
  ASSERT_EQ(half.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(half[k][0], before[k][0]);
    EXPECT_EQ(half[k][1], before[k][1]);
  }
}

TEST(Robustness, TheLastTrialsAreRearrangedSidesSwappedAndShiftedInTurn) {
  using enum BoxArrangement;
  std::vector<BoxArrangement> ten;
  for (int i = 0; i < 10; ++i)
    ten.push_back(arrangement_of(i, 10, 5));
  EXPECT_EQ(ten, (std::vector<BoxArrangement>{AsEvolved, AsEvolved, AsEvolved, AsEvolved, AsEvolved,
                                              SidesSwapped, Shifted, SidesSwapped, Shifted,
                                              SidesSwapped}));
  EXPECT_EQ(arrangement_of(0, 3, 3), SidesSwapped);
  EXPECT_EQ(arrangement_of(2, 3, 0), AsEvolved);
  EXPECT_EQ(default_rearranged(10), 5);
  EXPECT_EQ(default_rearranged(3), 1);
  EXPECT_EQ(default_rearranged(1), 0);
  EXPECT_EQ(default_rearranged(0), 0);
  // The seeds of a trial are those of its index, rearranged or not.
  const auto plain = unseen_trials(5, 10);
  const auto mixed = unseen_trials(5, 10, 5);
  ASSERT_EQ(mixed.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(plain[i].arrangement, AsEvolved);
    EXPECT_EQ(mixed[i].arrangement, ten[i]);
    EXPECT_EQ(mixed[i].map_seed, plain[i].map_seed);
    EXPECT_EQ(mixed[i].trial_seed, plain[i].trial_seed);
  }
  EXPECT_EQ(arrangements_text(mixed),
            "maps 0–4 as evolved; maps 5, 7, 9 sides swapped; maps 6, 8 shifted");
  EXPECT_EQ(arrangements_text(unseen_trials(5, 3, 1)), "maps 0, 1 as evolved; map 2 sides swapped");
  EXPECT_THROW(unseen_trials(5, 4, 5), InputError);
  EXPECT_THROW(unseen_trials(5, 4, -1), InputError);
  EXPECT_EQ(name(SidesSwapped), "sides swapped");
  EXPECT_EQ(name(Shifted), "shifted");
  EXPECT_EQ(name(AsEvolved), "as evolved");
}

// `def` with the groups of tall boxes at the given fractions of the way.
SimDef with_groups(SimDef def, double s1, double e1, double s2, double e2) {
  def.scene.group1_start_way = s1;
  def.scene.group1_end_way = e1;
  def.scene.group2_start_way = s2;
  def.scene.group2_end_way = e2;
  return def;
}

TEST(Robustness, RearrangedSettingsMoveTheGroupsAndNothingElse) {
  const SimDef paper = default_sim_def();
  EXPECT_EQ(arranged_sim_def(paper, BoxArrangement::AsEvolved), paper);
  const double end2 = 100.0 / 120.0;
  EXPECT_EQ(arranged_sim_def(paper, BoxArrangement::SidesSwapped),
            with_groups(paper, 0.70, end2, 0.40, 0.55));
  const SimDef shifted = arranged_sim_def(paper, BoxArrangement::Shifted);
  EXPECT_DOUBLE_EQ(shifted.scene.group1_start_way, 0.25);
  EXPECT_DOUBLE_EQ(shifted.scene.group1_end_way, 0.40);
  EXPECT_DOUBLE_EQ(shifted.scene.group2_start_way, 0.55);
  EXPECT_DOUBLE_EQ(shifted.scene.group2_end_way, end2 - 0.15);
  EXPECT_EQ(with_groups(shifted, 0.40, 0.55, 0.70, end2), paper) << "only the groups move";
  // Never before the start of the way: a first group at 0.05 moves by 0.05.
  const SimDef early = with_groups(paper, 0.05, 0.30, 0.50, 0.60);
  const SimDef moved = arranged_sim_def(early, BoxArrangement::Shifted);
  EXPECT_DOUBLE_EQ(moved.scene.group1_start_way, 0.0);
  EXPECT_DOUBLE_EQ(moved.scene.group2_end_way, 0.55);
}

// The tall boxes of a smooth corridor with `def`, in order along the corridor.
std::vector<BoxSpec> tall_boxes(const SimDef& def) {
  const SceneLayout l = make_scene_layout(def, SceneSpec{SceneKind::Corridor, Terrain::Smooth, 0});
  // The first three boxes are the side walls and the closed end.
  std::vector<BoxSpec> out(l.boxes.begin() + 3, l.boxes.end());
  std::sort(out.begin(), out.end(),
            [](const BoxSpec& a, const BoxSpec& b) { return a.centre_x_m < b.centre_x_m; });
  return out;
}

TEST(Robustness, SwappedSidesPutTheFirstGroupOnTheRightWall) {
  const SimDef paper = default_sim_def();
  const std::vector<BoxSpec> evolved = tall_boxes(paper);
  const std::vector<BoxSpec> swapped =
      tall_boxes(arranged_sim_def(paper, BoxArrangement::SidesSwapped));
  const std::vector<BoxSpec> shifted = tall_boxes(arranged_sim_def(paper, BoxArrangement::Shifted));
  ASSERT_EQ(evolved.size(), 6u);
  ASSERT_EQ(swapped.size(), 6u);
  ASSERT_EQ(shifted.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    // The first group met stands on the left wall (+y) as evolved, on the right (−y) swapped, over
    // the same stretch; shifted keeps the walls and moves it back.
    const double wall = i < 3 ? 1.0 : -1.0;
    EXPECT_GT(wall * evolved[i].centre_y_m, 0.0) << i;
    EXPECT_LT(wall * swapped[i].centre_y_m, 0.0) << i;
    EXPECT_DOUBLE_EQ(swapped[i].centre_y_m, -evolved[i].centre_y_m) << i;
    EXPECT_DOUBLE_EQ(swapped[i].centre_x_m, evolved[i].centre_x_m) << i;
    EXPECT_DOUBLE_EQ(swapped[i].size_x_m, evolved[i].size_x_m) << i;
    EXPECT_DOUBLE_EQ(swapped[i].size_y_m, evolved[i].size_y_m) << "same protrusion";
    EXPECT_DOUBLE_EQ(shifted[i].centre_y_m, evolved[i].centre_y_m) << i;
    EXPECT_LT(shifted[i].centre_x_m, evolved[i].centre_x_m) << i;
    EXPECT_DOUBLE_EQ(shifted[i].size_x_m, evolved[i].size_x_m) << "same widths";
  }
}

// A stand-in evaluator: keeps every job's settings and trial, fitness = the job's number.
class RecordingEvaluator final : public BatchEvaluator {
 public:
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override {
    TrialBatch b;
    for (const TrialJob& j : jobs) {
      defs.push_back(j.def ? std::optional<SimDef>(*j.def) : std::nullopt);
      pointers.push_back(j.def);
      trials.push_back(j.trial);
      TrialResult r;
      r.fitness = static_cast<double>(trials.size() - 1);
      b.results.push_back(r);
    }
    return b;
  }
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }
  std::vector<std::optional<SimDef>> defs;
  std::vector<const SimDef*> pointers;
  std::vector<TrialSpec> trials;
};

TEST(Robustness, RearrangedJobsCarryTheirOwnSettingsAndTheOthersTheRuns) {
  std::vector<BestOfRun> genomes(2);
  genomes[0].approach = "gt";
  genomes[1].approach = "canonical";
  const SimDef paper = default_sim_def();
  const SimDef easy{PhysicsDef{}, scene_def(ScenePreset::EasyV1), TerminalUnits{}};
  const std::vector<const SimDef*> defs = {&paper, &easy};
  const auto trials = unseen_trials(3, 4, 3);
  RecordingEvaluator rec;
  const auto fitness = rerun_on_unseen_trials(genomes, defs, trials, rec, {});
  ASSERT_EQ(rec.defs.size(), 8u);
  for (std::size_t j = 0; j < 8; ++j) {
    const std::size_t g = j / 4;
    const UnseenTrial& t = trials[j % 4];
    EXPECT_EQ(rec.trials[j], unseen_corridor_trial(t)) << j;
    ASSERT_TRUE(rec.defs[j].has_value()) << j;
    EXPECT_EQ(*rec.defs[j], arranged_sim_def(*defs[g], t.arrangement)) << j;
    // As evolved, the run's own SimDef object (the served one goes to the workers).
    if (t.arrangement == BoxArrangement::AsEvolved) {
      EXPECT_EQ(rec.pointers[j], defs[g]) << j;
    }
  }
  EXPECT_EQ(rec.defs[1]->scene.group1_start_way, 0.70) << "trial 1: sides swapped";
  EXPECT_EQ(rec.defs[2]->scene.group1_start_way, 0.25) << "trial 2: shifted";
  EXPECT_EQ(rec.defs[7]->scene.wall_friction, easy.scene.wall_friction)
      << "the run's own settings, boxes moved";
  EXPECT_EQ(fitness[1], (std::vector<double>{4, 5, 6, 7}));

  // The table's means per arrangement: trial 0 as evolved, 1 and 3 swapped, 2 shifted.
  const auto rows = robustness_table(genomes, trials, fitness, 100.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].trials_as_evolved, 1);
  EXPECT_DOUBLE_EQ(rows[1].mean_as_evolved, 4.0);
  EXPECT_EQ(rows[1].trials_rearranged, 3);
  EXPECT_DOUBLE_EQ(rows[1].mean_rearranged, 6.0);
  EXPECT_EQ(rows[1].trials_sides_swapped, 2);
  EXPECT_DOUBLE_EQ(rows[1].mean_sides_swapped, 6.0);
  EXPECT_EQ(rows[1].trials_shifted, 1);
  EXPECT_DOUBLE_EQ(rows[1].mean_shifted, 6.0);
  EXPECT_DOUBLE_EQ(rows[1].mean, 5.5);
  EXPECT_NE(robustness_markdown(rows, 100.0).find("| canonical | 1 | 4 | 5.5 | 4.0 | 6.0 | 4.0 |"),
            std::string::npos)
      << robustness_markdown(rows, 100.0);
  EXPECT_NE(robustness_csv(rows).find("\ncanonical,1,4,5.5,4,4,0,1,4,3,6,2,6,1,6\n"),
            std::string::npos)
      << robustness_csv(rows);
}

}  // namespace
}  // namespace snakebot::report
