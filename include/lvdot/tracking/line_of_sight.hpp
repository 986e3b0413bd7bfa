#pragma once
// Whether a tracked box is hidden from the sensor by another one, in the bird's-eye view.
#include <vector>

#include <Eigen/Core>

#include "lvdot/core/box.hpp"

namespace lvdot {

// True when one of `occluders` stands between `origin` and `target`'s centre: nearer the
// sensor than the target by more than `margin` (m) and within its own half width plus
// `margin` of the line of sight (planar). A person the detector missed in plain view is
// most likely still there; one behind another obstacle is hidden from the sensor.
bool hiddenBehind(const Eigen::Vector3d& origin, const Box3& target,
                  const std::vector<Box3>& occluders, double margin);

}  // namespace lvdot
