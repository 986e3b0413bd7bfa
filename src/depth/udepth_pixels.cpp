#include "lvdot/depth/udepth_pixels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace lvdot {

namespace {

struct Run {
  int column, start, end;  // sampled column index, rows inclusive
  int length() const { return end - start + 1; }
  bool overlaps(const Run& o) const { return start <= o.end && o.start <= end; }
};

// The gated run in progress in one column; runs of at least `min_rows` rows are kept.
struct OpenRun {
  int start = -1, last = -1;

  void close(int column, int min_rows, std::vector<Run>& out) {
    if (start >= 0 && last - start + 1 >= min_rows) out.push_back({column, start, last});
    start = -1;
  }
};

}  // namespace

std::optional<Box2> searchHeight(DepthView view, int u0, int u1, const DepthGate& gate,
                                 const UDepthConfig& config) {
  const cv::Mat& depth = view.image;
  if (depth.empty() || !isDepthImage(depth)) return std::nullopt;
  u0 = std::max(u0, 0);
  u1 = std::min(u1, depth.cols - 1);
  if (u1 < u0) return std::nullopt;
  const int step = std::max(1, config.search_column_step);
  const int max_gap = std::max(0, config.max_gap_rows);
  const int min_rows = std::max(1, config.min_run_rows);
  const int columns = (u1 - u0) / step + 1;
  thread_local std::vector<OpenRun> open;  // scratch kept between calls
  thread_local std::vector<Run> runs;
  open.assign(static_cast<std::size_t>(columns), OpenRun{});
  runs.clear();
  // Row-major over the clipped columns: each row is read as one contiguous slice.
  visitDepthRows(view, [&](const auto& rows) {
    for (int v = 0; v < depth.rows; ++v) {
      const auto row = rows[v];
      for (int c = 0; c < columns; ++c) {
        if (!gate.contains(row[u0 + c * step])) continue;
        OpenRun& r = open[c];
        if (r.start >= 0 && v - r.last - 1 > max_gap) r.close(c, min_rows, runs);
        if (r.start < 0) r.start = v;
        r.last = v;
      }
    }
  });
  for (int c = 0; c < columns; ++c) open[c].close(c, min_rows, runs);
  if (runs.empty()) return std::nullopt;
  // The obstacle is where it is seen longest; other columns count with their longest run
  // that overlaps that one, so the ceiling or floor at the same depth in a column beside
  // the obstacle does not stretch its box.
  const Run seed = *std::max_element(
      runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.length() < b.length(); });
  thread_local std::vector<int> chosen;  // per column: index into runs, or -1
  chosen.assign(static_cast<std::size_t>(columns), -1);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].overlaps(seed)) continue;
    int& best = chosen[runs[i].column];
    if (best < 0 || runs[i].length() > runs[best].length()) best = static_cast<int>(i);
  }
  int left = std::numeric_limits<int>::max(), right = -1;
  int top = std::numeric_limits<int>::max(), bottom = -1;
  for (int c = 0; c < columns; ++c) {
    if (chosen[c] < 0) continue;
    const Run& r = runs[chosen[c]];
    left = std::min(left, u0 + c * step);
    right = std::max(right, u0 + c * step);
    top = std::min(top, r.start);
    bottom = std::max(bottom, r.end);
  }
  // Each sampled column stands for the `step` columns up to the next one.
  right = std::min(right + step - 1, u1);
  return Box2{double(left), double(top), double(right + 1), double(bottom + 1)};
}

void regionCloud(DepthView view, const PinholeCamera& camera, const Pose& world_from_camera,
                 const Box2& box, const DepthGate& gate, const UDepthConfig& config, Cloud& out,
                 double* top) {
  out.clear();
  const cv::Mat& depth = view.image;
  double highest = -std::numeric_limits<double>::infinity();
  const int u0 = std::max(0, static_cast<int>(box.x1));
  const int v0 = std::max(0, static_cast<int>(box.y1));
  const int u1 = std::min(depth.cols, static_cast<int>(box.x2));  // exclusive
  const int v1 = std::min(depth.rows, static_cast<int>(box.y2));
  if (isDepthImage(depth) && camera.valid() && u1 > u0 && v1 > v0) {
    const double area = double(u1 - u0) * double(v1 - v0);
    const int step =
        std::max(1, static_cast<int>(std::ceil(std::sqrt(area / std::max(config.max_points, 1)))));
    const Eigen::Matrix3f r = world_from_camera.linear().cast<float>();
    const Eigen::Vector3f t = world_from_camera.translation().cast<float>();
    const float ifx = static_cast<float>(1.0 / camera.fx),
                ify = static_cast<float>(1.0 / camera.fy);
    const float cx = static_cast<float>(camera.cx), cy = static_cast<float>(camera.cy);
    const float ground = static_cast<float>(config.ground_height);
    const float roof = static_cast<float>(config.roof_height);
    visitDepthRows(view, [&](const auto& rows) {
      for (int v = v0; v < v1; v += step) {
        const auto row = rows[v];
        const float y = (static_cast<float>(v) - cy) * ify;
        for (int u = u0; u < u1; u += step) {
          const float z = row[u];
          if (!gate.contains(z)) continue;
          const Point p = r * Point((static_cast<float>(u) - cx) * ifx * z, y * z, z) + t;
          highest = std::max(highest, static_cast<double>(p.z()));
          if (p.z() > ground && p.z() < roof) out.push_back(p);
        }
      }
    });
  }
  if (top) *top = highest;
}

}  // namespace lvdot
