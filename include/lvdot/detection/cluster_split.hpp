#pragma once
// Splits a cluster that joins a person with a low object beside them — a pushed cart, a
// table, a chair. Clustering cannot separate them (they touch), but their heights can: the
// person is the only part that rises above `split_height`.
#include <Eigen/Core>
#include <vector>

#include "lvdot/core/cloud.hpp"
#include "lvdot/detection/whole_box.hpp"

namespace lvdot {

struct ClusterSplitConfig {
  bool enabled = true;
  double split_height = 1.2;  // m above the floor; only the person reaches above it
  double margin = 0.05;       // m, beyond the person's fitted radius a low point is not theirs
  int min_points = 8;         // each part keeps at least this many points, or no split
};

// The cluster as one or two clouds: the person-like tall part with the low points under it,
// and the rest. Unchanged (one cloud) when the tall part is not person-like or either part
// would be too small.
std::vector<Cloud> splitTallFromLow(const Cloud& cluster, const Eigen::Vector3d& viewpoint,
                                    const ClusterSplitConfig& config,
                                    const WholeBoxConfig& box_config);

}  // namespace lvdot
