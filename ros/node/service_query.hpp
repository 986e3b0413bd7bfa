#pragma once
// The query behind /lvdot/get_dynamic_obstacles: which dynamic obstacles are near a point.
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot::ros1 {

// The dynamic obstacles of `frame` whose box centre lies within `range` metres of
// `position`, nearest first (ties: smaller id first, so the answer is deterministic).
// A negative or NaN range, or a non-finite position, gives none; range = ∞ gives all.
std::vector<Obstacle> dynamicWithin(const ObstacleFrame& frame, const Eigen::Vector3d& position,
                                    double range);

}  // namespace lvdot::ros1
