// The experiment folder (docs/formats.md "Experiment folder"): DIR/<arm>/run-NN/, one run folder
// (common/run/run_folder.hpp) per run of each arm, and DIR/experiment.toml, its design. `snakebot
// experiment` writes it; the report and `snakebot status` read it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/run/run_folder.hpp"

namespace snakebot {

// The experiment folder's copy of its design (written by `snakebot experiment`).
inline constexpr const char* kExperimentDesignFile = "experiment.toml";

// The folder of an experiment's shared stage-1 runs (DIR/stage1/run-NN), which no arm may be
// named.
inline constexpr const char* kSharedStage1Folder = "stage1";

// Zero-padded run folder name, "run-07".
std::string run_folder_name(int run);
// NN of a folder named "run-NN" (digits only), else nothing.
std::optional<int> run_folder_index(std::string_view name);
// EXPERIMENT/ARM/run-NN.
std::filesystem::path run_folder_path(const std::filesystem::path& experiment,
                                      const std::string& arm, int run);

struct ArmRuns {
  std::string name;             // the arm's folder name
  std::vector<RunFolder> runs;  // by run index
};

// The run folders of an experiment folder, as found on disk (its design: master/experiment.hpp).
struct ExperimentFolder {
  std::filesystem::path dir;
  std::vector<ArmRuns> arms;  // canonical, seeding, gt first, others by name
  // DIR/stage1/run-NN, the shared stage-1 runs (experiment.shared_stage1), by run index: not an
  // arm, but the stage 1 of the paired arms' runs (attach_shared_stage1()).
  std::vector<RunFolder> stage1;
};

// Whether DIR is an experiment folder: it holds experiment.toml or DIR/<arm>/run-NN/ folders.
bool is_experiment_folder(const std::filesystem::path& dir);

// Where one run folder of an experiment folder is, before it is read.
struct RunFolderPlace {
  std::string arm;
  int index = 0;
  std::filesystem::path dir;
};
// Every DIR/<arm>/run-NN/ folder (not under DIR/report), arms in the order of ExperimentFolder,
// runs by index. Empty when there is none.
std::vector<RunFolderPlace> list_run_folders(const std::filesystem::path& dir);

// Reads DIR/<arm>/run-NN/ for every arm folder holding run folders (not DIR/report), and
// DIR/stage1/run-NN/ into `stage1`. Throws InputError if DIR does not exist or holds no run folder
// at all.
ExperimentFolder read_experiment_folder(const std::filesystem::path& dir);

// Run `index` of arm `arm` in `ex`, or nullptr if the experiment folder has no such run folder.
const RunFolder* find_run(const ExperimentFolder& ex, const std::string& arm, int index);

// A run of stage 2 alone seeded from a shared stage-1 run, made whole: the stage-1 run's stats
// rows first, then the run's own, their cumulative evaluations, simulations and wall seconds
// continued from the stage-1 run's totals, and the summary's counters summed; the paired run then
// reads as the two-stage run it stands for (Figure 5, Koza's effort). A stage-1 run that is not
// finished gives the run a problem instead (it is then no finished run).
RunFolder with_stage1(const RunFolder& run, const RunFolder* stage1);

// with_stage1() for every run of the `paired` arms (the design's shared_stage1), each with the
// stage-1 run of its index.
void attach_shared_stage1(ExperimentFolder& ex, const std::vector<std::string>& paired);

}  // namespace snakebot
