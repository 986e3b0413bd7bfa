#include "lvdot/fusion/fusion.hpp"

#include <numeric>

#include "lvdot/core/assignment.hpp"
#include "lvdot/fusion/person_split.hpp"

namespace lvdot {

namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[i])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

// Groups of LiDAR and visual boxes connected by 3D IoU above the threshold. A visual box
// may match several LiDAR boxes (one object broken in two by the LiDAR) and a LiDAR box
// several visual ones, and visual boxes match each other (one object seen by two cameras);
// each connected group is one object. Members: LiDAR indices first
// (0..nl-1), then visual ones (nl + j); groups ordered by their first member.
std::vector<std::vector<int>> matchGroups(const FusionInput& in, double threshold) {
  const int nl = static_cast<int>(in.lidar.size());
  const int n = nl + static_cast<int>(in.visual.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto box = [&](int i) -> const Box3& {
    return i < nl ? in.lidar[static_cast<std::size_t>(i)].box
                  : in.visual[static_cast<std::size_t>(i - nl)].box;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(i + 1, nl); j < n; ++j) {  // LiDAR-visual and visual-visual pairs
      if (iou(box(i), box(j)) <= threshold) continue;
      const int a = findRoot(parent, i), b = findRoot(parent, j);
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int r = findRoot(parent, i);
    int& g = group_of[static_cast<std::size_t>(r)];
    if (g < 0) {
      g = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(g)].push_back(i);
  }
  return groups;
}

Detection mergeGroup(const FusionInput& in, const std::vector<int>& members,
                     const FusionConfig& config, const WholeBoxConfig& whole_box) {
  const int nl = static_cast<int>(in.lidar.size());
  Detection out;
  bool first = true, first_lidar = true;
  Box3 lidar_box;
  for (const int m : members) {
    const bool is_lidar = m < nl;
    const Detection& d = is_lidar ? in.lidar[static_cast<std::size_t>(m)]
                                  : in.visual[static_cast<std::size_t>(m - nl)];
    out.box = first ? d.box : enclosing(out.box, d.box);
    out.visible = first ? d.visible : enclosing(out.visible, d.visible);
    if (is_lidar) {
      lidar_box = first_lidar ? d.box : enclosing(lidar_box, d.box);
      first_lidar = false;
    }
    out.points.insert(out.points.end(), d.points.begin(), d.points.end());
    out.sources |= d.sources;
    out.person = out.person || d.person;
    out.score = first ? d.score : std::max(out.score, d.score);
    first = false;
  }
  if (config.fused_box == FusedBox::kLidar && !first_lidar) out.box = lidar_box;
  if (config.fused_box == FusedBox::kPoints && !out.points.empty())
    out.box = estimateWholeBox(out.points, in.viewpoint, whole_box);
  return out;
}

// A box that holds several people becomes one box per person (the first camera whose
// boxes split it decides). Appends the result to `out`.
void splitBox(Detection d, const FusionInput& in, const FusionConfig& config,
              const WholeBoxConfig& whole_box, std::vector<Detection>& out, FusionStats& stats) {
  for (const CameraView& view : in.views) {
    const std::vector<int> persons =
        personsInside(d, view, config.split_coverage, config.split_max_overlap);
    if (persons.size() < 2) continue;
    std::vector<Detection> parts =
        splitByPersons(d, view, persons, config.split_min_points, in.viewpoint, whole_box);
    if (parts.empty()) continue;
    ++stats.split;
    for (Detection& p : parts) out.push_back(std::move(p));
    return;
  }
  out.push_back(std::move(d));
}

// The 2D person check: each person box confirms at most one 3D box, the one whose
// reprojection it overlaps best (Hungarian on 2D IoU), so a person walking in front of a
// pillar does not make the pillar a person too.
void markPersons(std::vector<Detection>& boxes, const FusionInput& in, const FusionConfig& config,
                 FusionStats& stats) {
  constexpr double kForbidden = 2.0;
  for (const CameraView& view : in.views) {
    if (view.boxes.empty() || boxes.empty()) continue;
    Eigen::MatrixXd cost =
        Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(boxes.size()),
                                  static_cast<Eigen::Index>(view.boxes.size()), kForbidden);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto rect = view.camera.projectBox(boxes[i].box, view.camera_from_world);
      if (!rect) continue;
      for (std::size_t j = 0; j < view.boxes.size(); ++j) {
        const double overlap = iou(view.boxes[j].box, *rect);
        if (overlap >= config.person_iou && overlap > 0.0)
          cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = 1.0 - overlap;
      }
    }
    for (const auto& [i, j] : solveAssignment(cost, kForbidden)) {
      Detection& d = boxes[static_cast<std::size_t>(i)];
      if (!d.person) ++stats.persons;
      d.person = true;
      d.sources |= kFromColor;
    }
  }
}

}  // namespace

std::optional<FusedBox> parseFusedBox(const std::string& name) {
  if (name == "enclosing") return FusedBox::kEnclosing;
  if (name == "points") return FusedBox::kPoints;
  if (name == "lidar") return FusedBox::kLidar;
  return std::nullopt;
}

std::string toString(FusedBox box) {
  switch (box) {
    case FusedBox::kEnclosing:
      return "enclosing";
    case FusedBox::kPoints:
      return "points";
    case FusedBox::kLidar:
      return "lidar";
  }
  return "?";
}

FusionResult fuse(const FusionInput& in, const FusionConfig& config,
                  const WholeBoxConfig& whole_box) {
  FusionResult result;
  const int nl = static_cast<int>(in.lidar.size());
  LidarCoverage coverage = config.lidar_coverage;
  coverage.origin = in.viewpoint;
  coverage.world_from_lidar = in.lidar_rotation;
  coverage.fov = in.lidar_fov;
  std::vector<Detection> boxes;
  for (const std::vector<int>& group : matchGroups(in, config.iou_threshold)) {
    const bool has_lidar = group.front() < nl;
    const bool has_visual = group.back() >= nl;
    if (has_lidar && !has_visual) {
      boxes.push_back(in.lidar[static_cast<std::size_t>(group.front())]);
    } else if (!has_lidar) {  // seen by one or more cameras only
      Detection v = group.size() == 1 ? in.visual[static_cast<std::size_t>(group.front() - nl)]
                                      : mergeGroup(in, group, config, whole_box);
      if (in.have_lidar && !config.keep_unconfirmed_visual && coverage.covers(v.box)) {
        result.stats.dropped_visual += static_cast<int>(group.size());
        continue;
      }
      result.stats.kept_visual += static_cast<int>(group.size());
      boxes.push_back(std::move(v));
    } else {
      for (const int m : group) result.stats.fused += m >= nl ? 1 : 0;
      boxes.push_back(mergeGroup(in, group, config, whole_box));
    }
  }
  result.detections.reserve(boxes.size());
  for (Detection& d : boxes)
    splitBox(std::move(d), in, config, whole_box, result.detections, result.stats);
  markPersons(result.detections, in, config, result.stats);
  return result;
}

}  // namespace lvdot
