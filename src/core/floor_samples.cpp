#include <algorithm>

#include "lvdot/core/floor.hpp"

namespace lvdot {

void appendScanSamples(const Cloud& points, const Pose& world_from_sensor, int stride, Cloud& out) {
  const Eigen::Matrix3f r = world_from_sensor.linear().cast<float>();
  const Eigen::Vector3f t = world_from_sensor.translation().cast<float>();
  const auto step = static_cast<std::size_t>(std::max(1, stride));
  for (std::size_t i = 0; i < points.size(); i += step)
    if (points[i].allFinite()) out.push_back(r * points[i] + t);
}

void appendDepthSamples(DepthView view, const PinholeCamera& cam, const Pose& world_from_camera,
                        int stride, double max_depth, Cloud& out) {
  const cv::Mat& depth = view.image;
  if (depth.empty() || !isDepthImage(depth) || !cam.valid()) return;
  const Eigen::Matrix3f r = world_from_camera.linear().cast<float>();
  const Eigen::Vector3f t = world_from_camera.translation().cast<float>();
  const int step = std::max(1, stride);
  const auto zmax = static_cast<float>(max_depth);
  visitDepthRows(view, [&](const auto& rows) {
    for (int v = step / 2; v < depth.rows; v += step) {
      const auto row = rows[v];
      const auto b = static_cast<float>((v - cam.cy) / cam.fy);
      for (int u = step / 2; u < depth.cols; u += step) {
        const float z = row[u];
        if (!(z >= 0.3f && z <= zmax)) continue;  // also drops NaN and no return (0)
        const Eigen::Vector3f p(z * static_cast<float>((u - cam.cx) / cam.fx), z * b, z);
        out.push_back(r * p + t);
      }
    }
  });
}

}  // namespace lvdot
