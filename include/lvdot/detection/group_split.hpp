#pragma once
// Splits a cluster of people walking side by side into one cluster per person. Closer
// than DBSCAN's radius (shoulders, swinging arms), a pair or a triple is one cluster,
// 1–2 m wide; its height profile still shows one head and shoulders per person, with a dip
// or a gap between them, where a shelf, a table top or a person's outstretched arms are
// level across. Seen from above, the top band of the cluster is fitted with k person centres
// (k-means, k = 2..max_people, no random numbers); the largest k whose parts are each one
// person, far enough apart with a dip between neighbours, wins, and every point of the
// cluster goes to its nearest centre.
#include <Eigen/Core>
#include <vector>

#include "lvdot/core/cloud.hpp"
#include "lvdot/detection/whole_box.hpp"

namespace lvdot {

struct GroupSplitConfig {
  bool enabled = true;
  double min_top = 1.2;         // m above the floor the cluster's top reaches (no table, cart)
  double band_depth = 0.6;      // m, the top band: points this close below the top …
  double band_floor = 1.0;      // m above the floor … and above this (heads and shoulders)
  int max_people = 4;           // most people one cluster is split into
  double min_separation = 0.4;  // m, two people's band centres at least this far apart
  double min_dip = 0.15;    // m, between neighbours' tops: the band's dip below the lower one …
  double min_gap = 0.15;    // m, … leaves an empty stretch this wide (or a gap between bodies)
  int min_band_points = 5;  // each person's top band keeps at least this many points
  // m, RMS of each person's band points off their main line: a body's visible half is an
  // arc; a wall strip seen through gaps in a crowd (the gaps look like gaps between bodies)
  // is straight. 0: no check.
  double min_thickness = 0.03;
  int min_points = 8;  // each part keeps at least this many points, or no split
};

// The cluster as one cloud per person, or nothing when it is not a group of people (then
// it stays as it is). Person-sized is box_config.person_max_width across the band's points.
std::vector<Cloud> splitGroup(const Cloud& cluster, const GroupSplitConfig& config,
                              const WholeBoxConfig& box_config);

}  // namespace lvdot
