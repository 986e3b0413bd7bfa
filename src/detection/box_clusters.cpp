#include "lvdot/detection/box_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lvdot/core/beam_edge.hpp"

namespace lvdot {

bool cutByBeams(const Box3& visible, const Eigen::Vector3d& viewpoint,
                const ClusterLimits& limits) {
  if (!std::isfinite(limits.cut_elevation_deg)) return false;
  // The lowest returns come from the near face, where the edge is highest.
  const Eigen::Vector3d lo = visible.min(), hi = visible.max();
  const Eigen::Vector2d near(std::clamp(viewpoint.x(), lo.x(), hi.x()),
                             std::clamp(viewpoint.y(), lo.y(), hi.y()));
  const double edge =
      beamEdgeHeight(viewpoint, limits.world_from_sensor, near, limits.cut_elevation_deg);
  return edge > limits.ground_height + limits.cut_margin && lo.z() <= edge + limits.cut_margin;
}

std::vector<Detection> boxClusters(std::vector<Cloud> clusters, const Eigen::Vector3d& viewpoint,
                                   const ClusterLimits& limits, const WholeBoxConfig& box_config,
                                   std::uint8_t source) {
  std::vector<Cloud> parts;
  parts.reserve(clusters.size());
  for (Cloud& cluster : clusters) {
    const Box3 visible = boundingBox(cluster);
    if (visible.size.head<2>().maxCoeff() <= box_config.person_max_width) {
      parts.push_back(std::move(cluster));  // already person-sized: nothing to split
      continue;
    }
    // A cluster reaching the roof band is structure whatever it joins (a wall seen between
    // people): its parts are not split off.
    std::vector<Cloud> people;
    if (visible.max().z() < limits.max_top) people = splitGroup(cluster, limits.groups, box_config);
    if (people.empty()) people.push_back(std::move(cluster));
    for (Cloud& person : people) {
      // A person of a group may still push a cart or touch a table.
      if (people.size() > 1 &&
          boundingBox(person).size.head<2>().maxCoeff() <= box_config.person_max_width) {
        parts.push_back(std::move(person));
        continue;
      }
      for (Cloud& part : splitTallFromLow(person, viewpoint, limits.split, box_config))
        parts.push_back(std::move(part));
    }
  }
  std::vector<Detection> out;
  out.reserve(parts.size());
  for (Cloud& points : parts) {
    const Box3 visible = boundingBox(points);
    if ((visible.size.array() > limits.max_size.array()).any()) continue;
    const bool cut = cutByBeams(visible, viewpoint, limits);
    if (visible.size.z() < limits.min_height && !cut) continue;
    if (visible.max().z() >= limits.max_top) continue;
    // A cluster cut by the beams continues below their edge: its whole box reaches the
    // floor however high the edge lies (a LiDAR pitched 15° forward-down sees people
    // behind it from 1.5 m up at 3 m). A level sensor's edge is below it: no change.
    WholeBoxConfig whole = box_config;
    if (cut) whole.max_floor_gap = std::numeric_limits<double>::infinity();
    Detection d;
    d.visible = visible;
    d.box = estimateWholeBox(points, viewpoint, whole);
    d.points = std::move(points);
    d.sources = source;
    out.push_back(std::move(d));
  }
  return out;
}

ClusterLimits clusterLimits(const Eigen::Vector3d& max_size, double min_height, double roof_height,
                            double structure_top_margin, const ClusterSplitConfig& split) {
  ClusterLimits limits{max_size, min_height, 1e9, split};
  if (structure_top_margin >= 0.0) limits.max_top = roof_height - structure_top_margin;
  return limits;
}

namespace {

// What boxClusters drops as structure: too large, or reaching the roof band.
bool structureSized(const Cloud& cluster, const ClusterLimits& limits) {
  const Box3 visible = boundingBox(cluster);
  return (visible.size.array() > limits.max_size.array()).any() ||
         visible.max().z() >= limits.max_top;
}

// Each structure-sized cluster replaced by the clusters of its points off its walls.
std::vector<Cloud> withoutWalls(std::vector<Cloud> clusters, const DbscanConfig& dbscan_config,
                                const ClusterLimits& limits) {
  std::vector<Cloud> out;
  out.reserve(clusters.size());
  for (Cloud& cluster : clusters) {
    if (!structureSized(cluster, limits)) {
      out.push_back(std::move(cluster));
      continue;
    }
    const Cloud rest = stripWalls(cluster, limits.walls);
    if (rest.size() == cluster.size()) {
      out.push_back(std::move(cluster));  // no wall in it: dropped as before
      continue;
    }
    for (Cloud& part : clustersFromLabels(rest, dbscan(rest, dbscan_config)))
      out.push_back(std::move(part));
  }
  return out;
}

}  // namespace

std::vector<Detection> clusterAndBox(const Cloud& cloud, const Eigen::Vector3d& viewpoint,
                                     DbscanConfig dbscan_config, const ClusterLimits& limits,
                                     const WholeBoxConfig& box_config, std::uint8_t source) {
  dbscan_config.origin = viewpoint.cast<float>();
  std::vector<Cloud> clusters = clustersFromLabels(cloud, dbscan(cloud, dbscan_config));
  if (limits.walls.enabled) clusters = withoutWalls(std::move(clusters), dbscan_config, limits);
  return boxClusters(std::move(clusters), viewpoint, limits, box_config, source);
}

}  // namespace lvdot
