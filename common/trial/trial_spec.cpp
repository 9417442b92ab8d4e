#include "common/trial/trial_spec.hpp"

#include <array>
#include <cinttypes>
#include <cstdio>
#include <utility>

#include "common/base/name_table.hpp"

namespace snakebot {

namespace {
constexpr std::array<std::pair<std::string_view, SceneKind>, 2> kSceneNames = {
    {{"plain", SceneKind::Plain}, {"corridor", SceneKind::Corridor}}};
constexpr std::array<std::pair<std::string_view, Terrain>, 2> kTerrainNames = {
    {{"smooth", Terrain::Smooth}, {"rough", Terrain::Rough}}};
}  // namespace

std::string_view name(SceneKind k) {
  return name_of(kSceneNames, k);
}
std::string_view name(Terrain t) {
  return name_of(kTerrainNames, t);
}
std::optional<SceneKind> scene_kind_from_name(std::string_view n) {
  return from_name(kSceneNames, n);
}
std::optional<Terrain> terrain_from_name(std::string_view n) {
  return from_name(kTerrainNames, n);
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
