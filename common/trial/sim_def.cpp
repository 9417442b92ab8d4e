#include "common/trial/sim_def.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/base/name_table.hpp"

namespace snakebot {

double PhysicsDef::snake_length_m() const {
  return 14.0 * segment_spacing_m + 2.0 * segment_radius_m;
}

int PhysicsDef::control_steps() const {
  return static_cast<int>(std::lround(trial_duration_s / control_step_s));
}

SceneDef scene_def(ScenePreset preset) {
  SceneDef s;
  s.preset = preset;
  if (preset == ScenePreset::EasyV1) {
    // The values every scene had before issue 21 (snakebot main edaca13).
    s.exit = CorridorExit::Open;
    s.wall_friction = 0.1;
    s.rough_box_count = 90;
    s.rough_size_min_m = 0.02;
    s.rough_size_max_m = 0.06;
    s.rough_height_min_m = 0.005;
    s.rough_height_max_m = 0.02;
  }
  return s;
}

namespace {
constexpr NameTable<ScenePreset, 2> kScenePresetNames = {
    {{"paper", ScenePreset::Paper}, {"easy-v1", ScenePreset::EasyV1}}};
constexpr NameTable<CorridorExit, 2> kCorridorExitNames = {
    {{"ends_trial", CorridorExit::EndsTrial}, {"open", CorridorExit::Open}}};
constexpr NameTable<CorridorLid, 2> kCorridorLidNames = {
    {{"open", CorridorLid::Open}, {"closed", CorridorLid::Closed}}};
}  // namespace

std::string_view name(ScenePreset p) {
  return name_of(kScenePresetNames, p);
}

std::string_view name(CorridorExit e) {
  return name_of(kCorridorExitNames, e);
}
SimDef default_sim_def() {
  return SimDef{};
}

namespace {

int read_int(TableReader& r, std::string_view key, int fallback, int lo, int hi) {
  return static_cast<int>(r.integer(key, fallback, lo, hi));
}

PhysicsDef read_physics(TableReader& r) {
  const PhysicsDef d;
  PhysicsDef p;
  p.segment_radius_m = r.real("segment_radius_m", d.segment_radius_m, 0.001, 1.0);
  p.segment_mass_kg = r.real("segment_mass_kg", d.segment_mass_kg, 1e-4, 100.0);
  p.segment_spacing_m = r.real("segment_spacing_m", d.segment_spacing_m, 0.002, 2.0);
  p.gravity_m_s2 = r.real("gravity_m_s2", d.gravity_m_s2, 0.0, 100.0);
  p.joint_limit_rad = r.real("joint_limit_rad", d.joint_limit_rad, 0.01, 1.5);
  p.servo_gain_per_s = r.real("servo_gain_per_s", d.servo_gain_per_s, 0.0, 1e6);
  p.servo_max_torque_nm = r.real("servo_max_torque_nm", d.servo_max_torque_nm, 0.0, 1e6);
  p.servo_max_speed_rad_s = r.real("servo_max_speed_rad_s", d.servo_max_speed_rad_s, 0.0, 1e6);
  p.motor_fudge_factor = r.real("motor_fudge_factor", d.motor_fudge_factor, 0.0, 1.0);
  p.desired_max_rate_rad_s = r.real("desired_max_rate_rad_s", d.desired_max_rate_rad_s, 0.0, 1e6);
  p.segment_friction = r.real("segment_friction", d.segment_friction, 0.0, 100.0);
  p.contact_soft_cfm = r.real("contact_soft_cfm", d.contact_soft_cfm, 0.0, 1.0);
  p.contact_soft_erp = r.real("contact_soft_erp", d.contact_soft_erp, 0.0, 1.0);
  p.contact_surface_layer_m =
      r.real("contact_surface_layer_m", d.contact_surface_layer_m, 0.0, 0.1);
  p.max_contacts_per_pair = read_int(r, "max_contacts_per_pair", d.max_contacts_per_pair, 1, 16);
  p.world_erp = r.real("world_erp", d.world_erp, 0.0, 1.0);
  p.world_cfm = r.real("world_cfm", d.world_cfm, 0.0, 1.0);
  p.solver_iterations = read_int(r, "solver_iterations", d.solver_iterations, 1, 1000);
  p.control_step_s = r.real("control_step_s", d.control_step_s, 1e-3, 1.0);
  p.substeps_per_control = read_int(r, "substeps_per_control", d.substeps_per_control, 1, 1000);
  // At least one control step: a trial of zero length has no fitness to measure.
  p.trial_duration_s = r.real("trial_duration_s", d.trial_duration_s, p.control_step_s, 3600.0);
  p.initial_pose_noise_m = r.real("initial_pose_noise_m", d.initial_pose_noise_m, 0.0, 0.01);
  p.max_joint_gap_m = r.real("max_joint_gap_m", d.max_joint_gap_m, 1e-6, 10.0);
  p.max_speed_m_s = r.real("max_speed_m_s", d.max_speed_m_s, 1e-3, 1e6);
  p.max_angular_speed_rad_s =
      r.real("max_angular_speed_rad_s", d.max_angular_speed_rad_s, 1e-3, 1e9);
  p.min_height_m = r.real("min_height_m", d.min_height_m, -100.0, 100.0);
  p.max_extent_m = r.real("max_extent_m", d.max_extent_m, 1.0, 1e6);
  if (p.segment_spacing_m < p.segment_radius_m)
    r.fail("segment_spacing_m",
           "must be at least segment_radius_m (the spheres' centres "
           "would pass each other)");
  return p;
}

SceneDef read_scene(TableReader& r, double segment_radius_m) {
  // The preset first: it gives every other key its default.
  const ScenePreset preset = r.choice("preset", ScenePreset::Paper, kScenePresetNames);
  const SceneDef d = scene_def(preset);
  SceneDef s;
  s.preset = preset;
  s.corridor_width_lengths = r.real("corridor_width_lengths", d.corridor_width_lengths, 0.5, 100.0);
  s.corridor_length_lengths =
      r.real("corridor_length_lengths", d.corridor_length_lengths, 1.5, 1000.0);
  s.start_clearance_m = r.real("start_clearance_m", d.start_clearance_m, 0.0, 1.0);
  s.exit = r.choice("exit", d.exit, kCorridorExitNames);
  s.wall_height_m = r.real("wall_height_m", d.wall_height_m, 0.01, 10.0);
  // A centre above the walls ends a trial as Escaped: a snake at rest must be below that.
  if (s.wall_height_m <= segment_radius_m) {
    char radius[32];
    std::snprintf(radius, sizeof radius, "%g", segment_radius_m);
    r.fail("wall_height_m", std::string("must exceed physics.segment_radius_m (") + radius +
                                " m): a segment on the floor has its centre at that height, and a "
                                "centre above the walls ends the trial as escaped");
  }
  s.wall_thickness_m = r.real("wall_thickness_m", d.wall_thickness_m, 0.01, 10.0);
  s.wall_friction = r.real("wall_friction", d.wall_friction, 0.0, 100.0);
  s.lid = r.choice("lid", d.lid, kCorridorLidNames);
  s.floor_friction = r.real("floor_friction", d.floor_friction, 0.0, 100.0);
  s.tall_boxes_per_group = read_int(r, "tall_boxes_per_group", d.tall_boxes_per_group, 0, 100);
  s.tall_box_protrusion = r.real("tall_box_protrusion", d.tall_box_protrusion, 0.0, 0.95);
  s.group1_start_way = r.real("group1_start_way", d.group1_start_way, 0.0, 1.0);
  s.group1_end_way = r.real("group1_end_way", d.group1_end_way, 0.0, 1.0);
  s.group2_start_way = r.real("group2_start_way", d.group2_start_way, 0.0, 1.0);
  s.group2_end_way = r.real("group2_end_way", d.group2_end_way, 0.0, 1.0);
  s.rough_box_count = read_int(r, "rough_box_count", d.rough_box_count, 0, 100000);
  s.rough_start_way = r.real("rough_start_way", d.rough_start_way, 0.0, 1.0);
  s.rough_end_way = r.real("rough_end_way", d.rough_end_way, 0.0, 1.0);
  s.rough_size_min_m = r.real("rough_size_min_m", d.rough_size_min_m, 1e-3, 1.0);
  s.rough_size_max_m = r.real("rough_size_max_m", d.rough_size_max_m, 1e-3, 1.0);
  s.rough_height_min_m = r.real("rough_height_min_m", d.rough_height_min_m, 1e-4, 1.0);
  s.rough_height_max_m = r.real("rough_height_max_m", d.rough_height_max_m, 1e-4, 1.0);
  s.rough_friction = r.real("rough_friction", d.rough_friction, 0.0, 100.0);
  // Ranges given as (start, end) or (min, max) pairs must be ordered.
  const auto ordered = [&r](std::string_view lo_key, double lo, std::string_view hi_key,
                            double hi) {
    if (lo > hi) r.fail(hi_key, "must not be below " + std::string(lo_key));
  };
  ordered("group1_start_way", s.group1_start_way, "group1_end_way", s.group1_end_way);
  ordered("group2_start_way", s.group2_start_way, "group2_end_way", s.group2_end_way);
  ordered("rough_start_way", s.rough_start_way, "rough_end_way", s.rough_end_way);
  ordered("rough_size_min_m", s.rough_size_min_m, "rough_size_max_m", s.rough_size_max_m);
  ordered("rough_height_min_m", s.rough_height_min_m, "rough_height_max_m", s.rough_height_max_m);
  return s;
}

TerminalUnits read_units(TableReader& r) {
  const TerminalUnits d;
  TerminalUnits u;
  u.time_rad_per_s = r.real("time_rad_per_s", d.time_rad_per_s, 0.0, 1e4);
  u.segment_id_rad = r.real("segment_id_rad", d.segment_id_rad, 0.0, 100.0);
  return u;
}

}  // namespace

SimDef read_sim_def(TableReader& root) {
  SimDef def;
  TableReader physics = root.sub("physics");
  def.physics = read_physics(physics);
  physics.finish();
  TableReader scene = root.sub("scene");
  def.scene = read_scene(scene, def.physics.segment_radius_m);
  scene.finish();
  TableReader controller = root.sub("controller");
  def.units = read_units(controller);
  controller.finish();
  return def;
}

}  // namespace snakebot
