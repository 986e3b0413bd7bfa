#pragma once
// The color image's part of the fusion: the 2D person check and the split of one 3D box
// that covers several people (paper §III-C/D).
#include <vector>

#include "lvdot/detection/whole_box.hpp"
#include "lvdot/fusion/fusion.hpp"

namespace lvdot {

// Person boxes of `view` that belong to `detection`: at least `split_coverage` of each lies
// inside the detection's reprojected whole box. Boxes that share more than
// `max_column_overlap` of their columns with a better-scored one are left out: such a
// person stands behind the other, and the columns cannot tell their points apart.
// Indices into view.boxes, ascending.
std::vector<int> personsInside(const Detection& detection, const CameraView& view,
                               double split_coverage, double max_column_overlap);

// Splits `detection` into one detection per person box in `persons` (indices into
// view.boxes): each point goes to the box its projection falls in (the nearest by column
// when in none or several), and each part gets its own whole box. Parts with fewer than
// `min_points` points are dropped; fewer than two parts left means no split (empty result).
std::vector<Detection> splitByPersons(const Detection& detection, const CameraView& view,
                                      const std::vector<int>& persons, int min_points,
                                      const Eigen::Vector3d& viewpoint,
                                      const WholeBoxConfig& whole_box);

}  // namespace lvdot
