#include "common/trial/trial_types.hpp"

#include "common/base/name_table.hpp"

#include <array>
#include <cinttypes>
#include <cstdio>
#include <utility>

namespace snakebot {

namespace {
constexpr std::array<std::pair<std::string_view, SceneKind>, 2> kSceneNames = {
    {{"plain", SceneKind::Plain}, {"corridor", SceneKind::Corridor}}};
constexpr std::array<std::pair<std::string_view, Terrain>, 2> kTerrainNames = {
    {{"smooth", Terrain::Smooth}, {"rough", Terrain::Rough}}};
constexpr std::array<std::pair<std::string_view, TrialStatus>, 4> kStatusNames = {
    {{"ok", TrialStatus::Ok},
     {"unstable", TrialStatus::Unstable},
     {"error", TrialStatus::Error},
     {"escaped", TrialStatus::Escaped}}};

}  // namespace

std::string_view name(SceneKind k) {
  return name_of(kSceneNames, k);
}
std::string_view name(Terrain t) {
  return name_of(kTerrainNames, t);
}
std::string_view name(TrialStatus s) {
  return name_of(kStatusNames, s);
}
std::optional<SceneKind> scene_kind_from_name(std::string_view n) {
  return from_name(kSceneNames, n);
}
std::optional<Terrain> terrain_from_name(std::string_view n) {
  return from_name(kTerrainNames, n);
}
std::optional<TrialStatus> trial_status_from_name(std::string_view n) {
  return from_name(kStatusNames, n);
}

std::string scene_text(const SceneSpec& scene) {
  // The plain has no terrain: --rough and --map-seed only shape the corridor.
  if (scene.kind == SceneKind::Plain) return "on the plain";
  char buf[128];
  std::snprintf(buf, sizeof buf, "in the corridor (%s terrain, map seed %" PRIu64 ")",
                std::string(name(scene.terrain)).c_str(), scene.map_seed);
  return buf;
}

}  // namespace snakebot
