#include "lvdot/fusion/person_split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvdot {

namespace {

// How much two boxes share their columns, over the narrower one's width.
double columnOverlap(const Box2& a, const Box2& b) {
  const double shared = std::min(a.x2, b.x2) - std::max(a.x1, b.x1);
  const double narrower = std::min(a.width(), b.width());
  return narrower > 0.0 ? std::max(shared, 0.0) / narrower : 1.0;
}

}  // namespace

std::vector<int> personsInside(const Detection& detection, const CameraView& view,
                               double split_coverage, double max_column_overlap) {
  std::vector<int> inside;
  const auto rect = view.camera.projectBox(detection.box, view.camera_from_world);
  if (!rect) return inside;
  for (std::size_t i = 0; i < view.boxes.size(); ++i) {
    if (coverage(view.boxes[i].box, *rect) >= split_coverage) inside.push_back(static_cast<int>(i));
  }
  // Highest score first, each kept box beside (not behind) those kept before it.
  std::stable_sort(inside.begin(), inside.end(), [&](int a, int b) {
    return view.boxes[static_cast<std::size_t>(a)].score >
           view.boxes[static_cast<std::size_t>(b)].score;
  });
  std::vector<int> out;
  for (const int i : inside) {
    const Box2& b = view.boxes[static_cast<std::size_t>(i)].box;
    bool beside = true;
    for (const int k : out)
      beside = beside &&
               columnOverlap(b, view.boxes[static_cast<std::size_t>(k)].box) <= max_column_overlap;
    if (beside) out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// The person box a pixel column belongs to: the one containing it, the nearest centre
// among several or none.
int ownerOf(double u, const CameraView& view, const std::vector<int>& persons) {
  int best = -1, inside = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < persons.size(); ++k) {
    const Box2& b = view.boxes[static_cast<std::size_t>(persons[k])].box;
    if (u >= b.x1 && u <= b.x2) ++inside;
  }
  for (std::size_t k = 0; k < persons.size(); ++k) {
    const Box2& b = view.boxes[static_cast<std::size_t>(persons[k])].box;
    const bool in = u >= b.x1 && u <= b.x2;
    if (inside == 1 && !in) continue;
    const double gap = std::abs(u - 0.5 * (b.x1 + b.x2));
    if (gap < best_gap) {
      best_gap = gap;
      best = static_cast<int>(k);
    }
  }
  return best;
}

}  // namespace

std::vector<Detection> splitByPersons(const Detection& detection, const CameraView& view,
                                      const std::vector<int>& persons, int min_points,
                                      const Eigen::Vector3d& viewpoint,
                                      const WholeBoxConfig& whole_box) {
  if (persons.size() < 2) return {};
  std::vector<Cloud> parts(persons.size());
  for (const Point& p : detection.points) {
    const auto px = view.camera.project(view.camera_from_world * p.cast<double>());
    if (!px) continue;  // behind the camera: no column to judge by
    const int k = ownerOf(px->x(), view, persons);
    if (k >= 0) parts[static_cast<std::size_t>(k)].push_back(p);
  }
  std::vector<Detection> out;
  for (Cloud& part : parts) {
    if (static_cast<int>(part.size()) < min_points) continue;
    Detection d;
    d.visible = boundingBox(part);
    d.box = estimateWholeBox(part, viewpoint, whole_box);
    d.points = std::move(part);
    d.sources = detection.sources | kFromColor;
    d.person = true;
    d.score = detection.score;
    out.push_back(std::move(d));
  }
  if (out.size() < 2) out.clear();
  return out;
}

}  // namespace lvdot
