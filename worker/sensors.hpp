// The laser range finders: one ray per segment, rigidly attached to it, all with the genome's
// orientation, range and activation threshold.
//
// Ray: points, in the segment's own frame, at angle `orientation` from the joint's horizontal
// axis (perpendicular to the body, toward +x at rest) toward the head (+y at rest); distances are
// measured from the sphere's surface, up to the range (an object touching the sphere is at 0).
// Reading: 1 - d / range for the nearest hit at distance d <= range (1 at contact, -> 0 at the
// range's end), 0 when nothing is in range. Rays see walls, the closed end, tall boxes and rough
// terrain; they do not see the floor, the lid or the snake's own body.
// Activation: segment i's sensor fires while the horizontal (axis 1) angle of joint min(i, 13) is
// >= the threshold; an inactive sensor reads 0, as if nothing were in range.
#pragma once

#include <array>
#include <cstdint>

#include "common/genome/genome.hpp"
#include "common/genome/tree_eval.hpp"
#include "worker/body.hpp"
#include "worker/world.hpp"

namespace snakebot {

// What one segment's sensor did in one control step.
enum class RayState : std::uint8_t {
  Off,    // inactive (the joint's angle is below the threshold): no ray was cast
  Clear,  // cast, nothing within range
  Hit,    // cast, an object within range
};

// One ray as cast, for the trajectory (the replay draws it): from the sphere's centre to the
// nearest hit (Hit) or to the end of the range (Clear); both ends are the centre when Off.
struct LrfRay {
  RayState state = RayState::Off;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d end = Eigen::Vector3d::Zero();    // m
};
using LrfRays = std::array<LrfRay, kSegmentCount>;

class LrfArray {
 public:
  // Creates the 15 rays (in a space of their own, not collided by the physics step).
  LrfArray(const LrfParams& params, const PhysicsDef& physics);
  LrfArray(const LrfArray&) = delete;
  LrfArray& operator=(const LrfArray&) = delete;

  // Reads every sensor against the obstacles (walls, boxes) among the geoms of `targets`; returns
  // how many were active and saw a hit. `rays`, if given, receives each ray as cast (it changes
  // no reading).
  int read(const SnakeBody& body, dSpaceID targets, SegmentValues& readings,
           LrfRays* rays = nullptr);

  // Whether segment i's sensor is active for the body's current joint angles.
  bool active(const SnakeBody& body, int segment) const;

 private:
  static void ray_callback(void* data, dGeomID a, dGeomID b);

  LrfParams params_;
  double range_m_;
  double radius_m_;
  Eigen::Vector3d direction_local_;  // unit ray direction in a segment's frame
  SpacePtr space_;
  std::array<dGeomID, kSegmentCount> rays_{};
  double nearest_m_ = 0;  // scratch of the ray callback
};

}  // namespace snakebot
