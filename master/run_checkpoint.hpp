// A run's checkpoints as the generation loop sees them: written after every generation (and at
// the end), the last one written remembered for the stop message, and read back for --resume
// with the refusal of a config that would change the evolution. The file format is
// common/run/checkpoint.hpp's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/genome/stage.hpp"
#include "common/run/checkpoint.hpp"
#include "master/run_config.hpp"

namespace snakebot {

// Whether --resume may use checkpoint.prev.xml when checkpoint.xml is corrupt.
enum class CheckpointFallback { Never, Previous };

// Checks a checkpoint's contents against the run's config as strictly as a genome file is read:
// the stage and generation within the run's stages and caps, the population and pool sizes, every
// genome under the rules of its stage (sensing, depth and size limits), finite fitness values,
// the terrain, the best genome, the counters and the stats rows. The digest only shows that the
// file is whole; this shows that it is a state the run can be in. InputError naming `source`.
void check_checkpoint(const CheckpointState& cp, const RunConfig& config,
                      const std::string& source);

// Checks that `dir` holds a run to resume (a folder with checkpoint.xml or checkpoint.prev.xml).
// InputError otherwise, saying what `dir` is (missing, not a folder, a run stopped before its
// first checkpoint, not a run folder) and what to do instead.
void check_run_to_resume(const std::string& dir);

// The config text the checkpoint of the run in `dir` holds (checkpoint.xml, or checkpoint.prev.xml
// when it is damaged and `fallback` allows it): what a resume reads when config.toml is missing.
// InputError as checkpoint_to_resume() says.
std::string checkpoint_config_text(const std::string& dir, CheckpointFallback fallback);

// Reads the checkpoint of the run in `dir` to continue it with `config`: checkpoint.xml, or
// checkpoint.prev.xml when it is corrupt and `fallback` allows it (saying so on stderr).
// InputError when there is none, when it is corrupt (and no fallback), or when `config` differs
// from the checkpoint's in a key that changes the evolution (naming the keys).
CheckpointState checkpoint_to_resume(const RunConfig& config, const std::string& dir,
                                     CheckpointFallback fallback);

// The checkpoints of one session of a run in `dir`.
class RunCheckpoints {
 public:
  explicit RunCheckpoints(std::string dir) : dir_(std::move(dir)) {}
  // Writes `s` as DIR/checkpoint.xml (the previous one kept, if intact) and remembers its place.
  CheckpointRotation save(const CheckpointState& s);
  // A session resumed from `s`, which is on disk.
  void resumed_from(const CheckpointState& s);
  // The stage and generation of the checkpoint this session wrote or resumed from; nothing
  // before the first one.
  struct Place {
    Stage stage;
    std::uint32_t generation;
  };
  std::optional<Place> last() const { return last_; }

 private:
  std::string dir_;
  std::optional<Place> last_;
};

}  // namespace snakebot
