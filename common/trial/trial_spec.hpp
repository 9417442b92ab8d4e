// What a trial is: its scene (plain or corridor, smooth or rough, map seed) and its trial seed.
// Shared by the master, the worker and the wire protocol; the simulation itself lives in worker/.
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

// Names used in configs, command lines, JSON and messages ("plain", "corridor", "smooth",
// "rough").
std::string_view name(SceneKind k);
std::string_view name(Terrain t);
std::optional<SceneKind> scene_kind_from_name(std::string_view n);
std::optional<Terrain> terrain_from_name(std::string_view n);

// "on the plain" or "in the corridor (rough terrain, map seed 1)".
std::string scene_text(const SceneSpec& scene);

}  // namespace snakebot
