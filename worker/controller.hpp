// The genome as a controller: every 40 ms control step it evaluates the horizontal tree, then the
// vertical one (whose ADF terminal is the horizontal tree's value of the same segment), for all 15
// segments at once, and turns the values into desired joint angles.
//
// Lane j of the trees drives joint j (between segments j and j + 1); lane 14 (the tail segment)
// drives no joint. A value is sanitised, clamped and slew-limited:
//   NaN -> 0 rad (straight), +-inf -> +-limit (the clamp), then clamped to +-joint_limit_rad,
//   then the desired angle moves toward it by at most desired_max_rate_rad_s x control_step_s.
#pragma once

#include "common/genome/genome.hpp"
#include "common/genome/tree_eval.hpp"
#include "common/trial/sim_def.hpp"
#include "worker/body.hpp"

namespace snakebot {

class Controller {
 public:
  Controller(const Genome& genome, const PhysicsDef& physics, const TerminalUnits& units);

  // Whether either tree reads the LRF terminal (if not, no ray needs to be cast).
  bool uses_lrf() const { return uses_lrf_; }

  // Updates `desired` for the control step starting at `time_s` (s since the trial's start),
  // given this step's LRF readings. `desired` carries the previous step's angles (0 at start).
  void update(double time_s, const SegmentValues& lrf, JointTargets& desired);

  // The clamped target of one raw tree value (no slew limit), rad.
  double target_of(double value) const;

 private:
  CompiledTree horizontal_;
  CompiledTree vertical_;
  bool uses_lrf_;
  double limit_rad_;
  double max_change_rad_;
  double time_rad_per_s_;
  TerminalInputs inputs_;
};

}  // namespace snakebot
