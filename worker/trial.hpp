// The 16-second trial: a fresh ODE world with the scene and the stretched Snakebot, 400 control
// steps of 40 ms (each: LRF readings, the genome's desired angles, then the physics sub-steps with
// the servos recomputed every sub-step), instability checks after every control step, escape
// checks (a sphere out of the corridor's inner volume) and peak height at every sub-step, fitness.
//
// Deterministic: ODE's global random generator is reseeded from the trial seed at the start of
// every trial and the world is built fresh, so (genome, scene, map seed, trial seed) gives a
// bit-identical result in any process and after any other trials. ODE's generator is global to
// the process: run one trial at a time per process (no threads).
#pragma once

#include <string>

#include "common/genome/genome.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"
#include "worker/trajectory.hpp"
#include "worker/world.hpp"

namespace snakebot {

class TrialRunner {
 public:
  // `pass` chooses how the snake meets the static scene; every choice gives the same results.
  explicit TrialRunner(const SimDef& def, StaticPass pass = StaticPass::Grid);

  // Runs one trial. Never throws and never returns NaN: a blown-up simulation ends with status
  // Unstable and fitness 0, a sphere out of the corridor other than through its exit (see
  // SceneLayout::inside) with Escaped and fitness 0, a genome that cannot be run (malformed tree)
  // with status Error.
  // `rec`, if given, receives the trajectory (one row per control step, plus the start).
  TrialResult run(const Genome& genome, const TrialSpec& spec, TrajectoryRecorder* rec = nullptr);

  // The same scene and body stepped for a whole trial with no controller and no sensors (the
  // servos hold the straight pose): the physics' own cost, for benchmarks.
  TrialResult run_uncontrolled(const TrialSpec& spec);

  const SimDef& def() const { return def_; }

 private:
  TrialResult simulate(const Genome* genome, const TrialSpec& spec, TrajectoryRecorder* rec);

  SimDef def_;
  StaticPass pass_;
};

// The result of a trial that could not be run: status Error, fitness 0, the reason `message`.
TrialResult trial_error(std::string message);

// The value given to dRandSetSeed for a trial seed.
unsigned long ode_seed_of(std::uint64_t trial_seed);

}  // namespace snakebot
