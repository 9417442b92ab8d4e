// The checkpoint of a run: everything needed to continue it bit-identically. An XML document
// (genomes in their XML form) ending with a digest comment that gives its length and FNV-1a
// hash, so a truncated or corrupt file is detected and named. Written atomically; the previous
// checkpoint is kept beside it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/stage.hpp"
#include "common/run/hall_of_fame.hpp"
#include "common/run/run_status.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

// One reusable trial result: a genome (by key) simulated on a scene with a trial seed.
struct CacheEntry {
  GenomeKey genome;
  SceneSpec scene;
  std::uint64_t trial_seed = 0;
  TrialStatus status = TrialStatus::Ok;
  double fitness = 0;
  bool operator==(const CacheEntry&) const = default;
};

struct CheckpointState {
  std::string config_text;            // the effective config (TOML)
  Stage stage = Stage::Locomotion;    // in the file: 1 sensorless plain, 2 corridor (canonical: 2)
  std::uint32_t generation = 0;       // generation of `population`, already evaluated
  Terrain terrain = Terrain::Smooth;  // curriculum state: rough terrain on once reached
  RunStatus status = RunStatus::Running;  // Running or Finished (a checkpoint is never Stopped)
  std::uint64_t evaluations = 0;          // (genome, trial) fitness values used
  std::uint64_t simulations = 0;          // trials actually simulated (cache misses)
  std::uint64_t operator_give_ups = 0;    // offspring replaced by a parent copy (limits)
  double wall_seconds = 0;                // wall time of all sessions so far, s
  std::vector<Genome> population;
  std::vector<double> fitness;
  std::vector<Genome> pool;  // the stage-1 pool (empty before stage 2)
  std::vector<double> pool_fitness;
  std::optional<Genome> best;  // best genome of the current stage so far
  double best_fitness = 0;
  std::uint32_t best_generation = 0;       // the generation of the stage that scored it so
  Terrain best_terrain = Terrain::Smooth;  // and its terrain: with the run's policies, its trials
  std::string stats_rows;                  // stats.csv rows written so far (without header)
  std::vector<CacheEntry> cache;
  // The run's hall of fame; none in a checkpoint of a snakebot before it (read all the same: the
  // resumed run starts its hall there, master/evolution.hpp).
  std::optional<HallOfFame> hall_of_fame;
  // Every field compared: a field added later is checked by the round-trip tests without edits.
  bool operator==(const CheckpointState&) const = default;
};

inline constexpr const char* kCheckpointFile = "checkpoint.xml";
// The checkpoint format this code reads and writes. Version 2: genomes of format version 2.
inline constexpr int kCheckpointFormatVersion = 2;
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.xml";

// The checkpoint as text.
std::string checkpoint_to_text(const CheckpointState& s);
// Parses checkpoint text; `source` names the file. Truncation, a wrong digest, malformed XML or
// values are InputErrors naming the file (and line where there is one).
CheckpointState checkpoint_from_text(const std::string& text, const std::string& source);

// What write_checkpoint() did with the checkpoint it replaced.
enum class CheckpointRotation {
  First,    // there was none: checkpoint.prev.xml (if any) left as it was
  Kept,     // it is now checkpoint.prev.xml
  Damaged,  // it was truncated or corrupt: replaced, and checkpoint.prev.xml left as it was
};

// Writes DIR/checkpoint.xml atomically (temporary file, fsync, rename), first copying the current
// one, when it is intact, to DIR/checkpoint.prev.xml (atomically too). So at every instant at
// least one valid checkpoint is on disk: a damaged checkpoint.xml (a resume with
// --fallback-previous) never replaces the good checkpoint.prev.xml.
CheckpointRotation write_checkpoint(const std::string& dir, const CheckpointState& s);
// Whether `text` is a whole checkpoint as written: its digest line matches what precedes it.
bool checkpoint_intact(const std::string& text);
// Reads a checkpoint file.
CheckpointState read_checkpoint(const std::string& path);

}  // namespace snakebot
