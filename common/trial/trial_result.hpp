// What a trial returns: its fitness, the measures behind it and its status. Shared by the
// master, the worker and the wire protocol.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace snakebot {

// The outcome class of a trial: Unstable = the physics blew up (fitness 0); Error = the trial
// could not be run at all (e.g. a malformed genome), also fitness 0; Escaped = a segment left the
// corridor other than through its exit (over a wall, a tall box or the closed end), fitness 0:
// the walls are obstacles that cannot be overcome, so getting over one is never rewarded.
enum class TrialStatus : std::uint8_t { Ok, Unstable, Error, Escaped };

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

// The status's name in JSON, files and messages ("ok", "unstable", "error", "escaped").
std::string_view name(TrialStatus s);
std::optional<TrialStatus> trial_status_from_name(std::string_view n);

}  // namespace snakebot
