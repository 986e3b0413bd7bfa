#pragma once
// Whole-object boxes from the visible points of a cluster (docs/design.md "Whole boxes").
// A sensor sees the near half of an object, and the LiDAR's lower field of view cuts its
// legs; the truth box is floor to top, full width and full depth. This stage estimates it.
#include <Eigen/Core>

#include "lvdot/core/box.hpp"
#include "lvdot/core/cloud.hpp"

namespace lvdot {

struct WholeBoxConfig {
  bool enabled = true;             // false: boxes around the visible points only (the reference)
  double floor_height = 0.0;       // m above the floor (pipeline.floor) obstacles stand on
  double max_floor_gap = 1.3;      // m, extend to the floor only boxes whose bottom is below this
  double person_diameter = 0.5;    // m, footprint prior of a person-like cluster
  double person_max_width = 0.8;   // m, widest visible chord that still counts as person-like
  double person_min_height = 1.0;  // m, shortest (floor to top) that still counts as person-like
  double prior_weight = 0.5;       // 0 = measured footprint only, 1 = prior only
  double max_hidden_depth = 1.0;   // m, most depth added behind a non-person object
};

// Whole box of the object whose visible points are `points`, seen from `viewpoint`
// (the sensor origin, world frame).
Box3 estimateWholeBox(const Cloud& points, const Eigen::Vector3d& viewpoint,
                      const WholeBoxConfig& config);

}  // namespace lvdot
