#include "worker/controller.hpp"

#include <algorithm>
#include <cmath>

namespace snakebot {

Controller::Controller(const Genome& genome, const PhysicsDef& physics, const TerminalUnits& units)
    : horizontal_(genome.horizontal),
      vertical_(genome.vertical),
      uses_lrf_(genome.horizontal.contains(Symbol::Lrf) || genome.vertical.contains(Symbol::Lrf)),
      limit_rad_(physics.joint_limit_rad),
      max_change_rad_(physics.desired_max_rate_rad_s * physics.control_step_s),
      time_rad_per_s_(units.time_rad_per_s) {
  for (int i = 0; i < kSegmentCount; ++i)
    inputs_.segment_id[i] = units.segment_id_rad * i;
  inputs_.lrf.setZero();
  inputs_.adf.setZero();
}

double Controller::target_of(double value) const {
  if (std::isnan(value)) return 0.0;
  return std::clamp(value, -limit_rad_, limit_rad_);
}

void Controller::update(double time_s, const SegmentValues& lrf, JointTargets& desired) {
  inputs_.time = time_rad_per_s_ * time_s;
  inputs_.lrf = lrf;
  // ADF belongs to the vertical tree; should a horizontal tree hold one, it reads 0, not stale.
  inputs_.adf.setZero();
  inputs_.adf = horizontal_.evaluate(inputs_);
  const SegmentValues v = vertical_.evaluate(inputs_);
  const auto approach = [this](double& current, double value) {
    const double change = std::clamp(target_of(value) - current, -max_change_rad_, max_change_rad_);
    current += change;
  };
  for (int j = 0; j < kJointCount; ++j) {
    const auto k = static_cast<std::size_t>(j);
    approach(desired.horizontal[k], inputs_.adf[j]);
    approach(desired.vertical[k], v[j]);
  }
}

}  // namespace snakebot
