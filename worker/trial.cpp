#include "worker/trial.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "common/base/random.hpp"
#include "worker/body.hpp"
#include "worker/controller.hpp"
#include "worker/scene.hpp"
#include "worker/sensors.hpp"
#include "worker/world.hpp"

namespace snakebot {

unsigned long ode_seed_of(std::uint64_t trial_seed) {
  // ODE's generator keeps 32 bits of the seed.
  return static_cast<unsigned long>(derive_seed(trial_seed, 0, 0, 0, StreamPurpose::TrialSeeds) &
                                    0xffffffffULL);
}

TrialResult trial_error(std::string message) {
  TrialResult failed;
  failed.status = TrialStatus::Error;
  failed.fitness = 0;
  failed.message = std::move(message);
  return failed;
}

namespace {

// "t = 1.24 s: segment 3 <what> <value>" with the value in 3 significant digits.
std::string describe(double t_s, const char* part, int index, const char* what, double value) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "t = %.2f s: %s %d %s %.3g", t_s, part, index, what, value);
  return buf;
}

// Why the body is unstable, or nothing if it is sound.
std::optional<std::string> instability(const SnakeBody& body, const PhysicsDef& p, double t_s) {
  for (int i = 0; i < kSegmentCount; ++i) {
    const dReal* x = dBodyGetPosition(body.segment(i));
    const dReal* v = dBodyGetLinearVel(body.segment(i));
    const dReal* w = dBodyGetAngularVel(body.segment(i));
    const Eigen::Vector3d pos(x[0], x[1], x[2]);
    const Eigen::Vector3d vel(v[0], v[1], v[2]);
    const Eigen::Vector3d ang(w[0], w[1], w[2]);
    if (!pos.allFinite() || !vel.allFinite() || !ang.allFinite())
      return describe(t_s, "segment", i, "has a non-finite state, e.g. x =", pos.x());
    if (vel.norm() > p.max_speed_m_s)
      return describe(t_s, "segment", i, "moves at (m/s)", vel.norm());
    if (ang.norm() > p.max_angular_speed_rad_s)
      return describe(t_s, "segment", i, "spins at (rad/s)", ang.norm());
    if (pos.z() < p.min_height_m) return describe(t_s, "segment", i, "sank to z (m) =", pos.z());
    if (std::abs(pos.x()) > p.max_extent_m || std::abs(pos.y()) > p.max_extent_m ||
        pos.z() > p.max_extent_m)
      return describe(t_s, "segment", i, "left the world at distance (m)", pos.norm());
  }
  for (int j = 0; j < kJointCount; ++j) {
    const double gap = body.joint_gap(j);
    if (!(gap <= p.max_joint_gap_m)) return describe(t_s, "joint", j, "pulled apart by (m)", gap);
  }
  return std::nullopt;
}

// The highest top (centre z + radius) of any sphere, m.
double highest_top(const SnakeBody& body, double radius_m) {
  double top = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSegmentCount; ++i)
    top = std::max(top, dBodyGetPosition(body.segment(i))[2] + radius_m);
  return top;
}

// Why the body has left the corridor other than through its exit (the first sphere whose centre
// is out of the layout's bounds, and where), or nothing. A sphere that has once reached the exit
// is free from then on (`past_exit`): it left the right way and may go round the walls' ends.
std::optional<std::string> escape(const SnakeBody& body, const SceneLayout& layout,
                                  std::array<bool, kSegmentCount>& past_exit, double t_s) {
  for (int i = 0; i < kSegmentCount; ++i) {
    const dReal* x = dBodyGetPosition(body.segment(i));
    auto& passed = past_exit[static_cast<std::size_t>(i)];
    passed = passed || x[0] >= layout.exit_x_m;
    if (passed || layout.contains(x[0], x[1], x[2])) continue;
    if (x[2] > layout.wall_height_m)
      return describe(t_s, "segment", i, "rose above the walls' height to centre z (m) =", x[2]);
    if (x[0] < 0.0)
      return describe(t_s, "segment", i, "got behind the closed end to x (m) =", x[0]);
    return describe(t_s, "segment", i, "got beyond a side wall to y (m) =", x[1]);
  }
  return std::nullopt;
}

}  // namespace

TrialRunner::TrialRunner(const SimDef& def, StaticPass pass) : def_(def), pass_(pass) {}

TrialResult TrialRunner::run(const Genome& genome, const TrialSpec& spec, TrajectoryRecorder* rec) {
  // A genome that cannot be evaluated is reported, not thrown: the worker must keep serving.
  // Not a check of the genome rules (the trial service's, on what arrives) but the tree
  // evaluator's precondition, kept for the callers that run genomes directly (eval, replay,
  // benchmarks): it reads a tree by arities and would run off the end of a malformed one.
  if (!genome.horizontal.well_formed() || !genome.vertical.well_formed())
    return trial_error(genome.horizontal.well_formed() ? "the vertical tree is malformed"
                                                       : "the horizontal tree is malformed");
  // The one catch of a trial: whatever stops the simulation becomes the trial's result.
  try {
    return simulate(&genome, spec, rec);
  } catch (const std::exception& e) {
    return trial_error(e.what());
  }
}

TrialResult TrialRunner::run_uncontrolled(const TrialSpec& spec) {
  return simulate(nullptr, spec, nullptr);
}

TrialResult TrialRunner::simulate(const Genome* genome, const TrialSpec& spec,
                                  TrajectoryRecorder* rec) {
  const PhysicsDef& p = def_.physics;
  const SceneLayout layout = make_scene_layout(def_, spec.scene);
  SimWorld world(p, pass_);
  build_scene(world, def_.scene, layout);

  // The trial seed perturbs the stretched pose (if configured) and seeds ODE's generator.
  SegmentPositions start = stretched_pose(p, layout.start_x_m);
  if (p.initial_pose_noise_m > 0) {
    Rng rng = derive_rng(spec.trial_seed, 0, 0, 1, StreamPurpose::TrialSeeds);
    for (auto& s : start) {
      s.x() += uniform(rng, -p.initial_pose_noise_m, p.initial_pose_noise_m);
      s.y() += uniform(rng, -p.initial_pose_noise_m, p.initial_pose_noise_m);
    }
  }
  dRandSetSeed(ode_seed_of(spec.trial_seed));
  SnakeBody body(world, p, start);

  std::optional<Controller> controller;
  std::optional<LrfArray> lrf;
  if (genome != nullptr) {
    controller.emplace(*genome, p, def_.units);
    if (controller->uses_lrf()) lrf.emplace(decode(genome->lrf), p);
  }

  const int steps = p.control_steps();
  const double dt = p.substep_s();
  const Eigen::Vector3d com0 = body.centre_of_mass();
  if (rec != nullptr) {
    rec->begin(steps);
    rec->record(0, 0.0, body);
  }
  TrialResult r;
  r.peak_height_m = highest_top(body, p.segment_radius_m);
  std::array<bool, kSegmentCount> past_exit{};
  const bool ends_at_exit =
      layout.kind == SceneKind::Corridor && def_.scene.exit == CorridorExit::EndsTrial;
  JointTargets desired;
  SegmentValues readings = SegmentValues::Zero();
  LrfRays rays{};
  for (int step = 0; step < steps; ++step) {
    const double t = step * p.control_step_s;
    if (lrf) {
      // Recording the rays changes no reading: the replay shows the trial evolution scored.
      r.sensor_activations +=
          lrf->read(body, world.static_space(), readings, rec != nullptr ? &rays : nullptr);
      if (rec != nullptr) rec->record_rays(step, rays);
    }
    if (controller) controller->update(t, readings, desired);
    // Height and escape are checked at every sub-step: a sphere may rise and fall within 40 ms.
    double step_peak = r.peak_height_m;
    std::optional<std::string> escaped;
    for (int s = 0; s < p.substeps_per_control; ++s) {
      body.drive_servos(desired);
      world.step(dt);
      step_peak = std::max(step_peak, highest_top(body, p.segment_radius_m));
      if (!escaped) escaped = escape(body, layout, past_exit, t + (s + 1) * dt);
    }
    const double t_end = (step + 1) * p.control_step_s;
    // A blown-up body may fly anywhere: Unstable comes first, and its metrics stay those of the
    // last sound step.
    if (auto why = instability(body, p, t_end)) {
      r.status = TrialStatus::Unstable;
      r.message = *why;
      break;
    }
    const Eigen::Vector3d com = body.centre_of_mass();
    r.progress_m = com.x() - com0.x();
    r.distance_m = (com - com0).head<2>().norm();
    r.peak_progress_m = std::max(r.peak_progress_m, r.progress_m);
    r.peak_height_m = step_peak;
    r.control_steps = step + 1;
    r.simulated_s = t_end;
    if (rec != nullptr) rec->record(step + 1, t_end, body);
    // Getting over a wall or a tall box ends the trial at the end of that control step.
    if (escaped) {
      r.status = TrialStatus::Escaped;
      r.message = *escaped;
      break;
    }
    // The paper's 120 is "the fitness required to clear the whole corridor": there it ends.
    if (ends_at_exit && com.x() >= layout.exit_x_m) {
      r.exit_time_s = t_end;
      break;
    }
  }
  r.pose_hash = body.pose_hash();
  const double progress = ends_at_exit ? std::min(r.progress_m, layout.way_m()) : r.progress_m;
  r.fitness = r.status == TrialStatus::Ok ? 120.0 * std::max(0.0, progress) / layout.way_m() : 0.0;
  return r;
}

}  // namespace snakebot
