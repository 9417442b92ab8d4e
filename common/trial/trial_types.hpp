// What a trial is (scene, map seed, trial seed) and what it returns. Shared by the master, the
// worker and the wire protocol; the simulation itself lives in worker/.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace snakebot {

// The environment of a trial: the open plain of stage 1 or the corridor of stage 2.
enum class SceneKind : std::uint8_t { Plain, Corridor };
// Whether the corridor's floor carries the small boxes of rough terrain (ignored on the plain).
enum class Terrain : std::uint8_t { Smooth, Rough };
// The outcome class of a trial: Unstable = the physics blew up (fitness 0); Error = the trial
// could not be run at all (e.g. a malformed genome), also fitness 0; Escaped = a segment left the
// corridor other than through its exit (over a wall, a tall box or the closed end), fitness 0:
// the walls are obstacles that cannot be overcome, so getting over one is never rewarded.
enum class TrialStatus : std::uint8_t { Ok, Unstable, Error, Escaped };

struct SceneSpec {
  SceneKind kind = SceneKind::Plain;
  Terrain terrain = Terrain::Smooth;
  std::uint64_t map_seed = 0;  // places and sizes the rough-terrain boxes
  bool operator==(const SceneSpec&) const = default;
};

// A trial is fully defined by (genome, scene, trial seed). The trial seed sets ODE's random
// generator and the small perturbation of the initial pose.
struct TrialSpec {
  SceneSpec scene;
  std::uint64_t trial_seed = 0;
  bool operator==(const TrialSpec&) const = default;
};

struct TrialResult {
  double fitness = 0.0;          // 120 x progress / (start-to-exit distance), >= 0; 0 if not Ok;
                                 // at most 120 in a corridor whose exit ends the trial
  double progress_m = 0.0;       // final progress of the centre of mass along the axis (+x), m
  double distance_m = 0.0;       // straight-line horizontal displacement of the centre of mass, m
  double peak_progress_m = 0.0;  // largest progress reached at any control step, m
  double peak_height_m = 0.0;    // highest top (centre z + radius) of any sphere over the trial,
                                 // sampled at every physics sub-step, m
  int sensor_activations = 0;    // (control step, segment) pairs with an active LRF seeing a hit
  int control_steps = 0;         // control steps completed (400 for a full 16 s trial)
  double simulated_s = 0.0;      // simulated time completed, s
  // When the centre of mass reached the corridor's exit, ending the trial (scene.exit =
  // "ends_trial"), s; empty when it did not (and always on the plain or with exit "open").
  std::optional<double> exit_time_s;
  TrialStatus status = TrialStatus::Ok;
  std::string message;          // why a trial is Unstable, Escaped or Error; empty when Ok
  std::uint64_t pose_hash = 0;  // hash of the bit patterns of every body's final pose
  bool operator==(const TrialResult&) const = default;
};

// Names used in configs, command lines, JSON and messages ("plain", "corridor", "smooth",
// "rough", "ok", "unstable", "error", "escaped").
std::string_view name(SceneKind k);
std::string_view name(Terrain t);
std::string_view name(TrialStatus s);
std::optional<SceneKind> scene_kind_from_name(std::string_view n);
std::optional<Terrain> terrain_from_name(std::string_view n);
std::optional<TrialStatus> trial_status_from_name(std::string_view n);

// "on the plain" or "in the corridor (rough terrain, map seed 1)".
std::string scene_text(const SceneSpec& scene);

}  // namespace snakebot
