// The Snakebot's body: 15 spheres linked by 14 universal joints, each with two position servos.
// Axis 1 of a joint is vertical at rest (it turns the joint in the horizontal plane), axis 2 is
// horizontal and perpendicular to the body at rest (it turns the joint in the vertical plane).
// The actuators are named after their axes, as in the paper (Figure 2): the vertical actuator
// drives axis 1, the horizontal actuator axis 2.
#pragma once

#include <ode/ode.h>
#include <Eigen/Core>

#include <array>
#include <cstdint>

#include "common/genome/genome.hpp"
#include "common/trial/sim_def.hpp"
#include "worker/world.hpp"

namespace snakebot {

inline constexpr int kJointCount = kSegmentCount - 1;

using JointValues = std::array<double, kJointCount>;

// Desired turning angles of every joint, rad: horizontal actuator = axis 2 (horizontal axis,
// turns in the vertical plane), vertical actuator = axis 1 (vertical axis, horizontal plane).
struct JointTargets {
  JointValues horizontal{};
  JointValues vertical{};
};

using SegmentPositions = std::array<Eigen::Vector3d, kSegmentCount>;

// The stretched starting pose: segment 0 (the head) at +y, segment 14 at -y, all centres on the
// line x = `x_m`, at height = radius (resting on the floor), centred on y = 0.
SegmentPositions stretched_pose(const PhysicsDef& physics, double x_m);

class SnakeBody {
 public:
  // Creates bodies, sphere geoms (in world.snake_space()) and joints at `start`.
  SnakeBody(SimWorld& world, const PhysicsDef& physics, const SegmentPositions& start);
  SnakeBody(const SnakeBody&) = delete;
  SnakeBody& operator=(const SnakeBody&) = delete;

  dBodyID segment(int i) const { return bodies_[static_cast<std::size_t>(i)]; }
  dGeomID geom(int i) const { return geoms_[static_cast<std::size_t>(i)]; }
  dJointID joint(int j) const { return joints_[static_cast<std::size_t>(j)]; }

  // Current turning angle of joint j's horizontal actuator (axis 2, the vertical plane) and of its
  // vertical actuator (axis 1, the horizontal plane), rad.
  double horizontal_angle(int j) const { return dJointGetUniversalAngle2(joint(j)); }
  double vertical_angle(int j) const { return dJointGetUniversalAngle1(joint(j)); }

  // Sets every motor's velocity command from the servo law, targets clamped to the joint limit;
  // call before every physics sub-step.
  void drive_servos(const JointTargets& desired);

  Eigen::Vector3d position(int i) const;
  // Mean of the segment centres (all segments have the same mass), m.
  Eigen::Vector3d centre_of_mass() const;
  // Distance between the two anchors of joint j: 0 for an intact joint, m.
  double joint_gap(int j) const;
  // FNV-1a hash of the bit patterns of every segment's position and orientation quaternion.
  std::uint64_t pose_hash() const;

 private:
  PhysicsDef physics_;
  std::array<dBodyID, kSegmentCount> bodies_{};
  std::array<dGeomID, kSegmentCount> geoms_{};
  std::array<dJointID, kJointCount> joints_{};
};

}  // namespace snakebot
