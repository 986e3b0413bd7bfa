#include "lvdot/viz/depth_debug.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "lvdot/core/depth_pixels.hpp"

namespace lvdot {

namespace {

void drawBox(cv::Mat& image, const Box2& b, const cv::Scalar& color, int thickness) {
  cv::rectangle(image, cv::Point(static_cast<int>(b.x1), static_cast<int>(b.y1)),
                cv::Point(static_cast<int>(b.x2), static_cast<int>(b.y2)), color, thickness);
}

void legend(cv::Mat& image, const char* text, int row, const cv::Scalar& color) {
  cv::putText(image, text, cv::Point(8, 18 + 18 * row), cv::FONT_HERSHEY_SIMPLEX, 0.5, color, 1,
              cv::LINE_AA);
}

}  // namespace

cv::Mat renderDepthBoxes(const DepthSnapshot& s, const PinholeCamera& camera, double max_depth) {
  if (s.depth.empty()) return {};
  const cv::Mat depth = depthMetres({s.depth, s.metres_per_unit});
  cv::Mat scaled;
  depth.convertTo(scaled, CV_8U, 255.0 / std::max(max_depth, 0.1));
  cv::Mat image;
  cv::applyColorMap(255 - scaled, image, cv::COLORMAP_JET);
  image.setTo(cv::Scalar(0, 0, 0), depth == 0.0f);  // no return: black
  const Pose cam_from_world = s.world_from_camera.inverse();
  for (const Detection& d : s.dbscan)
    if (auto b = camera.projectBox(d.visible, cam_from_world)) drawBox(image, *b, {0, 230, 255}, 1);
  for (const Box2& b : s.udepth.image_boxes) drawBox(image, b, {255, 255, 0}, 1);
  for (const Detection& d : s.ensemble)
    if (auto b = camera.projectBox(d.visible, cam_from_world)) drawBox(image, *b, {0, 0, 255}, 2);
  legend(image, "DBSCAN", 0, {0, 230, 255});
  legend(image, "U-depth", 1, {255, 255, 0});
  legend(image, "ensemble", 2, {0, 0, 255});
  return image;
}

cv::Mat renderUDepthMap(const DepthSnapshot& s) {
  const cv::Mat& map = s.udepth.umap;
  if (map.empty()) return {};
  cv::Mat scaled;
  double hi = 0.0;
  cv::minMaxLoc(map, nullptr, &hi);
  map.convertTo(scaled, CV_8U, hi > 0 ? 255.0 / hi : 1.0);
  const int zoom = 3;
  cv::Mat image;
  cv::cvtColor(scaled, image, cv::COLOR_GRAY2BGR);
  cv::resize(image, image, cv::Size(), zoom, zoom, cv::INTER_NEAREST);
  std::vector<char> kept(s.udepth.regions.size(), 0);
  for (int r : s.udepth.region_of)
    if (r >= 0 && r < static_cast<int>(kept.size())) kept[r] = 1;
  for (std::size_t i = 0; i < s.udepth.regions.size(); ++i) {
    const UDepthRegion& g = s.udepth.regions[i];
    cv::rectangle(image, cv::Point(g.col0 * zoom, g.bin0 * zoom),
                  cv::Point((g.col1 + 1) * zoom - 1, (g.bin1 + 1) * zoom - 1),
                  kept[i] ? cv::Scalar(0, 220, 0) : cv::Scalar(150, 150, 150), kept[i] ? 2 : 1);
  }
  return image;
}

}  // namespace lvdot
