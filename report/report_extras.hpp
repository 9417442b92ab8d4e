// What the simulation-backed parts add to an experiment report (filled by the caller that can
// simulate): the best genomes for the Eq. 1 check, the robustness re-runs, Figure 6's panels and
// the replay pages.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// One approach's Figure 6: the plot and a line saying what it shows (run, map, fitness).
struct Figure6Panel {
  std::string approach;
  FigureResult figure;
  std::string caption;  // with the run, the trial's fitness, map and trial seeds
};

// One approach's replay page, a file beside report.md: its best run's best genome in 3D in the
// trial that scored it, as `snakebot replay --run` writes it.
struct ReplayLink {
  std::string approach;
  int run = 0;
  std::string file;  // e.g. "replay_gt.html"
  std::string text;  // what it shows: the trial, its fitness, the re-run's check
};

struct ReportExtras {
  // The best genomes of finished runs (read from their best.xml), for the Eq. 1 check.
  std::vector<BestOfRun> best_genomes;
  std::optional<std::vector<RobustnessRow>> robustness;  // per approach
  std::string robustness_note;                           // how it was computed (maps, seeds)
  std::vector<BestOfRun> robustness_genomes;             // the genomes re-evaluated ...
  std::vector<std::vector<double>> robustness_fitness;   // ... and their fitness per unseen trial
  std::vector<UnseenTrial> robustness_trials;            // those trials (seeds, arrangement)
  std::vector<std::string> simulation_problems;          // best.xml or config.toml not usable
  std::vector<Figure6Panel> figure6;                     // one per approach shown
  std::optional<FigureResult> figure6_stacked;           // all of them in one figure (fig6.png)
  std::string figure6_note;                              // which map and trial they show
  std::vector<ReplayLink> replays;                       // one per approach with a page
};

}  // namespace snakebot::report
