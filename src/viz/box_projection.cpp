#include "lvdot/viz/box_projection.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace lvdot {

namespace {

// The 8 corners of a box, corner i taking max along the axes whose bit is set.
std::array<Eigen::Vector3d, 8> corners(const Box3& box) {
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i)
    out[static_cast<std::size_t>(i)] = {i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                        i & 4 ? hi.z() : lo.z()};
  return out;
}

cv::Point2d pixel(const PinholeCamera& c, const Eigen::Vector3d& p) {
  return {c.fx * p.x() / p.z() + c.cx, c.fy * p.y() / p.z() + c.cy};
}

// Clips segment a–b to the image rectangle [0, width] × [0, height] (Liang–Barsky); false
// when nothing of it is inside.
bool clipToImage(cv::Point2d& a, cv::Point2d& b, double width, double height) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x, width - a.x, a.y, height - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const cv::Point2d start = a;
  a = start + t0 * cv::Point2d(dx, dy);
  b = start + t1 * cv::Point2d(dx, dy);
  return true;
}

}  // namespace

std::vector<Segment2> projectBoxEdges(const Box3& box_world, const Pose& camera_from_world,
                                      const PinholeCamera& camera, double near) {
  std::vector<Segment2> out;
  if (!camera.valid() || !box_world.center.allFinite() || !box_world.size.allFinite()) return out;
  std::array<Eigen::Vector3d, 8> c = corners(box_world);
  for (Eigen::Vector3d& p : c) p = camera_from_world * p;
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;  // each edge once: from the corner with the bit clear
      Eigen::Vector3d p = c[static_cast<std::size_t>(i)], q = c[static_cast<std::size_t>(i | bit)];
      if (p.z() < near && q.z() < near) continue;
      if (p.z() < near) p = q + (near - q.z()) / (p.z() - q.z()) * (p - q);
      if (q.z() < near) q = p + (near - p.z()) / (q.z() - p.z()) * (q - p);
      Segment2 s{pixel(camera, p), pixel(camera, q)};
      if (clipToImage(s.a, s.b, camera.width, camera.height)) out.push_back(s);
    }
  return out;
}

PinholeCamera scaledCamera(const PinholeCamera& camera, double scale) {
  PinholeCamera c = camera;
  c.fx *= scale;
  c.fy *= scale;
  // Pixel centres: the centre of pixel 0 stays the centre of pixel 0.
  c.cx = (camera.cx + 0.5) * scale - 0.5;
  c.cy = (camera.cy + 0.5) * scale - 0.5;
  c.width = static_cast<int>(std::lround(camera.width * scale));
  c.height = static_cast<int>(std::lround(camera.height * scale));
  return c;
}

int drawObstacles(cv::Mat& image, const std::vector<Obstacle>& obstacles,
                  const Pose& camera_from_world, const PinholeCamera& camera) {
  int drawn = 0;
  const int thickness = std::max(1, camera.height / 240);
  const double font = 0.4 * std::max(1.0, camera.height / 360.0);
  const auto px = [](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  };
  for (const Obstacle& o : obstacles) {
    const std::vector<Segment2> edges = projectBoxEdges(o.box, camera_from_world, camera);
    if (edges.empty()) continue;
    ++drawn;
    const cv::Scalar color = o.dynamic ? kDynamicColor : kStaticColor;
    cv::Point2d top = edges.front().a;
    for (const Segment2& s : edges) {
      cv::line(image, px(s.a), px(s.b), color, thickness, cv::LINE_AA);
      for (const cv::Point2d& p : {s.a, s.b})
        if (p.y < top.y) top = p;
    }
    const std::string label = std::to_string(o.id) + (o.dynamic ? " dyn" : " static");
    const cv::Point at(std::clamp(px(top).x, 0, std::max(0, image.cols - 40)),
                       std::max(px(top).y - 4, 12));
    cv::putText(image, label, at, cv::FONT_HERSHEY_SIMPLEX, font, color, thickness, cv::LINE_AA);
  }
  return drawn;
}

}  // namespace lvdot
