#include "lvdot/viz/video_frame.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "lvdot/viz/bev.hpp"
#include "lvdot/viz/box_projection.hpp"

namespace lvdot {

namespace {

int even(double x) {
  return 2 * std::max(1, static_cast<int>(std::lround(x / 2.0)));
}

// Both panels' height, even.
int panelHeight(const VideoConfig& config) {
  return even(config.height);
}

// The camera panel's width: the camera's aspect at the panel's height (4:3 without one).
int cameraPanelWidth(const VideoConfig& config, const PinholeCamera& camera) {
  const double aspect =
      camera.valid() ? static_cast<double>(camera.width) / camera.height : 4.0 / 3;
  return even(panelHeight(config) * aspect);
}

cv::Mat cameraPanel(const VideoScene& scene, const VideoConfig& config) {
  const int width = cameraPanelWidth(config, scene.camera), height = panelHeight(config);
  if (scene.image.empty() || !scene.camera.valid()) {
    cv::Mat panel(height, width, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::putText(panel, "no camera image", cv::Point(10, height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(220, 220, 220), 1, cv::LINE_AA);
    return panel;
  }
  // Scaled first, drawn after: the lines stay sharp and cost the small image's pixels.
  const double scale = static_cast<double>(height) / scene.camera.height;
  cv::Mat small;
  cv::resize(scene.image, small, cv::Size(width, height), 0, 0,
             scene.image.type() == CV_32FC1 ? cv::INTER_NEAREST : cv::INTER_AREA);
  cv::Mat panel = cameraPicture(small, config.max_depth);
  if (scene.have_pose) {
    PinholeCamera camera = scaledCamera(scene.camera, scale);
    camera.width = width;
    camera.height = height;
    drawObstacles(panel, scene.obstacles.obstacles, scene.world_from_camera.inverse(), camera);
  }
  return panel;
}

cv::Mat bevPanel(const VideoScene& scene, const VideoConfig& config) {
  BevScene bev;
  const Eigen::Vector3d at = scene.world_from_body.translation();
  const Eigen::Vector3d half(config.bev_range, config.bev_range, 1.0);
  bev.bounds = Box3::fromMinMax(at - half, at + half);
  if (scene.cloud) bev.cloud = *scene.cloud;
  bev.obstacles = scene.obstacles;
  bev.robot = scene.world_from_body;
  // renderBev adds a 30 px margin on each side: aim its square at the panel's size.
  const int side = panelHeight(config);
  const double ppm = std::max(1.0, (side - 60.0) / (2.0 * config.bev_range));
  cv::Mat image = renderBev(bev, ppm);
  cv::Mat panel;
  cv::resize(image, panel, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  return panel;
}

}  // namespace

cv::Mat cameraPicture(const cv::Mat& image, double max_depth) {
  if (image.type() != CV_32FC1) return image.clone();
  cv::Mat scaled;  // 0 (near) … 255 (max_depth and beyond)
  image.convertTo(scaled, CV_8UC1, 255.0 / std::max(max_depth, 1e-3));
  cv::Mat picture;
  // Bone (near white, far dark blue-grey): the red and blue boxes stand out on it.
  cv::applyColorMap(255 - scaled, picture, cv::COLORMAP_BONE);
  picture.setTo(cv::Scalar(0, 0, 0), image <= 0.0f);  // no return; NaN compares false
  picture.setTo(cv::Scalar(0, 0, 0), image != image);
  return picture;
}

cv::Size videoFrameSize(const VideoConfig& config, const PinholeCamera& camera) {
  return {cameraPanelWidth(config, camera) + panelHeight(config),
          panelHeight(config) + even(config.bar_height)};
}

cv::Mat renderVideoFrame(const VideoScene& scene, const VideoConfig& config) {
  const cv::Size size = videoFrameSize(config, scene.camera);
  cv::Mat frame(size, CV_8UC3, cv::Scalar(30, 30, 30));
  const cv::Mat left = cameraPanel(scene, config), right = bevPanel(scene, config);
  left.copyTo(frame(cv::Rect(0, 0, left.cols, left.rows)));
  right.copyTo(frame(cv::Rect(left.cols, 0, right.cols, right.rows)));
  const int bar_top = panelHeight(config);
  const int filled =
      static_cast<int>(std::lround(std::clamp(scene.progress, 0.0, 1.0) * size.width));
  cv::rectangle(frame, cv::Rect(0, bar_top + 2, filled, size.height - bar_top - 4),
                cv::Scalar(50, 140, 50), cv::FILLED);
  cv::putText(frame, scene.title, cv::Point(6, size.height - 5), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return frame;
}

}  // namespace lvdot
