// Definition structs of the simulation, with the unit of every field, and their defaults (as
// Box2D's b2WorldDef / b2DefaultWorldDef). A config's [physics], [scene] and [controller] tables
// override the defaults; configs/sim.toml lists every key. The simulation is in worker/.
#pragma once

#include <cstdint>
#include <string_view>

#include "common/base/config_reader.hpp"

namespace snakebot {

// The Snakebot's body, its actuators, contacts, the solver and the instability thresholds.
struct PhysicsDef {
  // Body: 15 identical spheres on a line, neighbours linked by universal joints.
  double segment_radius_m = 0.03;               // sphere radius, m
  double segment_mass_kg = 0.15;                // mass of one sphere, kg
  double segment_spacing_m = 0.07;              // distance between neighbouring centres, m
  double gravity_m_s2 = 9.81;                   // downward gravitational acceleration, m/s^2
  double joint_limit_rad = 0.7853981633974483;  // both axes of every joint stop at +-this, rad

  // Actuators: position servos as ODE joint motors, recomputed every physics sub-step:
  // motor velocity = clamp(gain x (desired - actual), +-max speed), motor force <= max torque.
  double servo_gain_per_s = 200.0;       // proportional gain, 1/s (80 tracked 0.05 rad RMS)
  double servo_max_torque_nm = 2.0;      // ODE dParamFMax, N m
  double servo_max_speed_rad_s = 15.0;   // cap of the motor's velocity command, rad/s
  double motor_fudge_factor = 0.0;       // ODE dParamFudgeFactor(2): 0 stops torn joints at stops
  double desired_max_rate_rad_s = 6.25;  // desired angle's change limit (0.25 rad per 40 ms), rad/s

  // Contacts (ODE dContactApprox1, soft contacts).
  double segment_friction = 1.0;           // Coulomb coefficient of the spheres' surface; a
                                           // contact uses the smaller of its two surfaces'
  double contact_soft_cfm = 1e-4;          // ODE soft_cfm of contacts, m/N (ODE units)
  double contact_soft_erp = 0.5;           // ODE soft_erp of contacts, dimensionless
  double contact_surface_layer_m = 0.001;  // ODE surface layer: allowed penetration, m
  int max_contacts_per_pair = 4;           // contact points generated per touching pair

  // Solver and time.
  double world_erp = 0.5;          // ODE world ERP (also the joints' stop ERP), dimensionless
  double world_cfm = 1e-5;         // ODE world CFM (also the joints' stop CFM), ODE units
  int solver_iterations = 20;      // dWorldQuickStep iterations per sub-step
  double control_step_s = 0.04;    // the controller's period: desired angles change this often, s
  int substeps_per_control = 6;    // physics sub-steps per control step (0.04 / 6 = 6.67 ms)
  double trial_duration_s = 16.0;  // simulated length of a trial, s (400 control steps)
  double initial_pose_noise_m = 1e-6;  // max. offset of each sphere's start (x, y), drawn from the
                                       // trial seed; 0 for the exact stretched pose, m

  // Instability: checked after every control step; any of these ends the trial as Unstable.
  double max_joint_gap_m = 0.02;            // distance between a joint's two anchors, m
  double max_speed_m_s = 20.0;              // linear speed of any sphere, m/s
  double max_angular_speed_rad_s = 1000.0;  // angular speed of any sphere, rad/s
  double min_height_m = 0.0;                // lowest allowed sphere centre (floor at 0), m
  double max_extent_m = 200.0;              // largest |x|, |y| or z of a sphere centre, m

  // Derived values.
  double snake_length_m() const;  // end to end when stretched: 14 spacings + 2 radii, m
  double substep_s() const { return control_step_s / substeps_per_control; }
  int control_steps() const;  // control steps in a trial (16 s / 40 ms = 400)
  bool operator==(const PhysicsDef&) const = default;
};

// Whether a lid closes the corridor at the walls' height, so that nothing can climb out.
enum class CorridorLid : std::uint8_t { Open, Closed };

// What happens when the snake's centre of mass reaches the corridor's exit.
enum class CorridorExit : std::uint8_t {
  EndsTrial,  // the trial ends there, fitness 120 (the whole corridor), the time recorded
  Open,       // the trial goes on past the exit and the fitness may pass 120 (easy-v1)
};

// The corridor a config starts from (scene.preset): every [scene] key it leaves out takes the
// preset's value (docs/manual.md "Scenes").
enum class ScenePreset : std::uint8_t {
  Paper,   // calibrated to the paper's task (docs/results.md "Calibration"); the default
  EasyV1,  // the corridor of every experiment before issue 21 (results/mid, mid-pool*, laptop)
};

// Geometry of the scenes. Lengths along the corridor are fractions of "the way": the distance
// from the snake's starting centre of mass to the corridor's exit (fitness 120 = the whole way).
// The member defaults are the Paper preset's values; scene_def(ScenePreset) gives either.
struct SceneDef {
  ScenePreset preset = ScenePreset::Paper;  // which preset the other values started from
  double corridor_width_lengths = 1.0;      // inner width, in snake lengths
  double corridor_length_lengths = 7.0;     // from the closed end's inner face to the exit, lengths
  double start_clearance_m = 0.005;         // gap between the closed end and the stretched snake, m
  CorridorExit exit = CorridorExit::EndsTrial;  // what reaching the exit does
  double wall_height_m = 0.9;                   // walls and tall boxes, m (docs/manual.md "Scenes")
  double wall_thickness_m = 0.1;                // walls and closed end, m
  double wall_friction = 1.0;                   // Coulomb coefficient of walls, tall boxes and lid
  CorridorLid lid = CorridorLid::Open;  // Closed: a ceiling at wall height (not in the paper)
  double floor_friction = 1.0;          // Coulomb coefficient of the floor (plain and corridor)

  // Tall boxes: group 1 stands on the left wall (+y), group 2 on the right wall (-y).
  int tall_boxes_per_group = 3;           // boxes side by side along the corridor in each group
  double tall_box_protrusion = 0.4;       // how far they reach into the corridor, fraction of width
  double group1_start_way = 0.40;         // where group 1 begins, fraction of the way
  double group1_end_way = 0.55;           // where group 1 ends
  double group2_start_way = 0.70;         // where group 2 begins
  double group2_end_way = 100.0 / 120.0;  // where group 2 ends: fitness 100 = past it

  // Rough terrain: boxes of random size, place and yaw on the floor, from the map seed.
  int rough_box_count = 400;         // number of small boxes
  double rough_start_way = 0.10;     // first x of the rough region, fraction of the way
  double rough_end_way = 0.95;       // last x of the rough region, fraction of the way
  double rough_size_min_m = 0.03;    // side length (x and y, drawn separately), m
  double rough_size_max_m = 0.10;    // m
  double rough_height_min_m = 0.01;  // m
  double rough_height_max_m = 0.05;  // m
  double rough_friction = 1.0;       // Coulomb coefficient of the small boxes
  bool operator==(const SceneDef&) const = default;
};

// The scene a preset names, every value at the preset's.
SceneDef scene_def(ScenePreset preset);
// "paper", "easy-v1"; "ends_trial", "open".
std::string_view name(ScenePreset p);
std::string_view name(CorridorExit e);

// The units of the GP terminals: what value `time` and `segment_ID` take, in rad, so that the
// paper's Eq. 1 form C1 sin(ID + time + C2) is a sidewinding gait.
struct TerminalUnits {
  double time_rad_per_s = 3.5 * 3.141592653589793;  // time terminal = this x t (t in s), rad/s
  double segment_id_rad = 0.55;                     // segment_ID = this x index (0..14), rad
  bool operator==(const TerminalUnits&) const = default;
};

struct SimDef {
  PhysicsDef physics;
  SceneDef scene;
  TerminalUnits units;
  bool operator==(const SimDef&) const = default;
};

SimDef default_sim_def();

// Reads the sub-tables [physics], [scene] and [controller] of a config (absent keys keep their
// defaults), range-checks every value and calls finish() on each sub-table (not on `root`, whose
// other tables belong to other readers). Throws InputError naming file, line and key.
SimDef read_sim_def(TableReader& root);

}  // namespace snakebot
