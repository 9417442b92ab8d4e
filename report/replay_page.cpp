#include "report/replay_page.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <system_error>
#include <utility>

#include "common/base/errors.hpp"
#include "report/replay_assets.hpp"
#include "worker/controller.hpp"
#include "worker/trial.hpp"

namespace snakebot::report {

namespace {

using nlohmann::json;

// A position in the page's unit (0.1 mm): integers keep the page small, and 0.1 mm is far
// below what a screen shows of a 3 cm sphere.
long long to_unit(double metres, int step) {
  if (!std::isfinite(metres))
    throw RuntimeFailure("replay: control step " + std::to_string(step) +
                         " has a non-finite position; nothing to draw");
  return std::llround(metres / kReplayUnitM);
}

void put_point(json& array, const Eigen::Vector3d& p, int step) {
  for (int c = 0; c < 3; ++c)
    array.push_back(to_unit(p[c], step));
}

json scene_json(const ReplayTrial& trial, const SceneLayout& layout) {
  json boxes = json::array();
  for (const BoxSpec& b : layout.boxes)
    boxes.push_back({{"centre", {b.centre_x_m, b.centre_y_m, b.centre_z_m}},
                     {"size", {b.size_x_m, b.size_y_m, b.size_z_m}},
                     {"yaw_rad", b.yaw_rad},
                     {"kind", std::string(box_kind(b, layout))}});
  return {{"kind", std::string(name(trial.spec.scene.kind))},
          {"terrain", std::string(name(trial.spec.scene.terrain))},
          {"map_seed", trial.spec.scene.map_seed},
          {"start_x_m", layout.start_x_m},
          {"exit_x_m", layout.exit_x_m},
          {"way_m", layout.way_m()},
          {"width_m", layout.width_m},
          {"wall_height_m", layout.wall_height_m},
          {"lid_height_m", layout.lid_height_m},
          {"boxes", std::move(boxes)}};
}

int ray_code(RayState s) {
  switch (s) {
    case RayState::Off:
      return 0;
    case RayState::Clear:
      return 1;
    case RayState::Hit:
      return 2;
  }
  return 0;
}

// `text` with each token of `fills` (each must occur exactly once in `text`) replaced by its
// value, in one pass: a value is never searched for tokens.
std::string fill_template(const std::string& text,
                          const std::vector<std::pair<std::string, std::string>>& fills) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // (position in text, index in fills)
  for (std::size_t i = 0; i < fills.size(); ++i) {
    const std::size_t pos = text.find(fills[i].first);
    if (pos == std::string::npos || text.find(fills[i].first, pos + 1) != std::string::npos)
      throw RuntimeFailure("replay: the page template must hold " + fills[i].first +
                           " exactly once (report/replay/viewer.html)");
    at.emplace_back(pos, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t from = 0;
  for (const auto& [pos, i] : at) {
    out.append(text, from, pos - from);
    out += fills[i].second;
    from = pos + fills[i].first.size();
  }
  out.append(text, from, std::string::npos);
  return out;
}

// Inline text must not close its <script> element: "</script" in any case.
void check_inlinable(const std::string& text, const char* what) {
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos)
    throw RuntimeFailure(std::string("replay: ") + what +
                         " contains </script and cannot be inlined into the page");
}

}  // namespace

// A wall-kind box whose near face is at or past the closed end (x >= 0) and that reaches into
// the corridor's inner width is a tall box.
std::string_view box_kind(const BoxSpec& b, const SceneLayout& layout) {
  if (b.kind == SurfaceKind::Rough) return "rough";
  const bool past_closed_end = b.centre_x_m - 0.5 * b.size_x_m >= -1e-9;
  const bool reaches_in = std::abs(b.centre_y_m) - 0.5 * b.size_y_m < 0.5 * layout.width_m - 1e-9;
  return past_closed_end && reaches_in ? "tall_box" : "wall";
}

ReplayTrial record_replay_trial(const Genome& genome, const SimDef& def, const TrialSpec& spec) {
  ReplayTrial out;
  out.def = def;
  out.spec = spec;
  out.sensing = Controller(genome, def.physics, def.units).uses_lrf();
  TrajectoryRecorder rec;
  TrialRunner runner(def);
  out.result = runner.run(genome, spec, &rec);
  out.rows = rec.rows();
  return out;
}

std::string replay_data_json(const ReplayTrial& trial) {
  if (trial.rows.empty()) throw RuntimeFailure("replay: the trial recorded no control step");
  const SceneLayout layout = make_scene_layout(trial.def, trial.spec.scene);
  const double way = layout.way_m();
  const Eigen::Vector3d com0 = trial.rows.front().centre_of_mass;
  json com = json::array();
  json segments = json::array();
  json rays = json::array();
  json progress = json::array();
  json fitness = json::array();
  for (const TrajectoryRow& row : trial.rows) {
    put_point(com, row.centre_of_mass, row.step);
    for (const Eigen::Vector3d& s : row.segments)
      put_point(segments, s, row.step);
    for (const LrfRay& ray : row.rays) {
      rays.push_back(ray_code(ray.state));
      put_point(rays, ray.state == RayState::Off ? Eigen::Vector3d::Zero() : ray.end, row.step);
    }
    // As the trial measures them (worker/trial.cpp): progress along +x, fitness 120 x progress
    // over the way. At the last row of an ok trial this is the trial's fitness, bit for bit.
    const double p = row.centre_of_mass.x() - com0.x();
    progress.push_back(p);
    fitness.push_back(120.0 * std::max(0.0, p) / way);
  }
  const TrialResult& r = trial.result;
  const json data = {{"format", "snakebot-replay"},
                     {"version", 1},
                     {"title", trial.title},
                     {"subtitle", trial.subtitle},
                     {"unit_m", kReplayUnitM},
                     {"control_step_s", trial.def.physics.control_step_s},
                     {"segment_count", kSegmentCount},
                     {"segment_radius_m", trial.def.physics.segment_radius_m},
                     {"scene", scene_json(trial, layout)},
                     {"trial",
                      {{"trial_seed", trial.spec.trial_seed},
                       {"fitness", r.fitness},
                       {"status", std::string(name(r.status))},
                       {"message", r.message},
                       {"progress_m", r.progress_m},
                       {"control_steps", r.control_steps},
                       {"sensor_activations", r.sensor_activations},
                       {"sensing", trial.sensing}}},
                     {"frames",
                      {{"count", trial.rows.size()},
                       {"com", std::move(com)},
                       {"segments", std::move(segments)},
                       {"rays", std::move(rays)},
                       {"progress_m", std::move(progress)},
                       {"fitness", std::move(fitness)}}}};
  // Inside <script type="application/json">, "</" would let "</script>" in a title end it early;
  // "<\/" is the same JSON string.
  std::string text = data.dump();
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

std::string replay_page_html(const ReplayTrial& trial) {
  const std::string three = replay_assets::three_js();
  const std::string orbit = replay_assets::orbit_controls_js();
  const std::string viewer = replay_assets::viewer_js();
  check_inlinable(three, "three.min.js");
  check_inlinable(orbit, "OrbitControls.js");
  check_inlinable(viewer, "viewer.js");
  return fill_template(
      replay_assets::viewer_html(),
      {{"/*@VIEWER_CSS@*/", replay_assets::viewer_css()},
       {"/*@REPLAY_DATA@*/", replay_data_json(trial)},
       {"/*@THREE_JS@*/", "// three.js r111 (MIT licence), Debian's libjs-three\n" + three},
       {"/*@ORBIT_CONTROLS_JS@*/", orbit},
       {"/*@VIEWER_JS@*/", viewer}});
}

void write_replay_page(const std::filesystem::path& path, const std::string& html) {
  namespace fs = std::filesystem;
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw RuntimeFailure("cannot write the replay page " + tmp.string());
    out.write(html.data(), static_cast<std::streamsize>(html.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw RuntimeFailure("error while writing the replay page " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw RuntimeFailure("cannot write the replay page " + path.string() + ": " + ec.message());
  }
}

}  // namespace snakebot::report
