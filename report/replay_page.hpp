// The replay page: one self-contained HTML file that shows one recorded trial in 3D in a browser
// (three.js and our viewer inlined, the trial's data as JSON inside): the scene, the 15 segments
// moving through the trial, the centre of mass's trace, every laser ray while it is cast, time,
// progress and fitness so far. Format of the data: docs/formats.md, "Replay page".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"
#include "worker/scene.hpp"
#include "worker/trajectory.hpp"

namespace snakebot::report {

// One trial as the page shows it: what was run, its result and every control step's pose.
struct ReplayTrial {
  std::string title;     // shown at the top, e.g. the genome file
  std::string subtitle;  // e.g. the scene and seeds
  SimDef def;            // the simulation settings the trial ran with
  TrialSpec spec;
  bool sensing = false;  // whether the genome's trees read `lrf` (it casts rays)
  TrialResult result;
  std::vector<TrajectoryRow> rows;  // one per control step, from the start (step 0)
};

// Runs `genome` in `spec` with worker's TrialRunner (the code evolution runs), recording every
// control step. Title and subtitle are left empty.
ReplayTrial record_replay_trial(const Genome& genome, const SimDef& def, const TrialSpec& spec);

// What a box of the scene is, as the page colours it and Figure 6 draws it: "wall" (side walls,
// the closed end, the lid), "tall_box" or "rough" (the rough terrain's small boxes).
std::string_view box_kind(const BoxSpec& b, const SceneLayout& layout);

// Positions in the page's data are integers in this unit (0.1 mm), m.
inline constexpr double kReplayUnitM = 1e-4;

// The page's data as JSON text (format "snakebot-replay", version 1). RuntimeFailure when the
// trial has no recorded row or a row is not finite.
std::string replay_data_json(const ReplayTrial& trial);

// The whole page: the template report/replay/viewer.html with its stylesheet, three.js, its
// OrbitControls, the viewer and the data inlined. RuntimeFailure if an inlined script would end
// its <script> element early.
std::string replay_page_html(const ReplayTrial& trial);

// Writes `html` to `path` through a temporary file beside it, renamed over `path` once complete:
// a failure leaves an existing file untouched. RuntimeFailure naming the file.
void write_replay_page(const std::filesystem::path& path, const std::string& html);

}  // namespace snakebot::report
