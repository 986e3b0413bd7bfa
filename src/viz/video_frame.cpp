#include "lvdot/viz/video_frame.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/viz/bev.hpp"
#include "lvdot/viz/box_projection.hpp"

namespace lvdot {

namespace {

// Points drawn in the bird's-eye panel at most (each is a cv::circle).
constexpr std::size_t kBevPoints = 3000;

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

}  // namespace

void cameraPicture(const cv::Mat& image, double max_depth, cv::Mat& picture, cv::Mat& scratch) {
  if (image.type() != CV_32FC1) {
    image.copyTo(picture);
    return;
  }
  // 255 (near) … 0 (max_depth and beyond); bone: near white, far dark blue-grey, so the red
  // and blue boxes stand out on it.
  image.convertTo(scratch, CV_8UC1, 255.0 / std::max(max_depth, 1e-3));
  cv::bitwise_not(scratch, scratch);
  cv::applyColorMap(scratch, picture, cv::COLORMAP_BONE);
  cv::compare(image, 0.0, scratch, cv::CMP_LE);  // no return
  picture.setTo(cv::Scalar(0, 0, 0), scratch);
  cv::compare(image, image, scratch, cv::CMP_NE);  // NaN
  picture.setTo(cv::Scalar(0, 0, 0), scratch);
}

cv::Mat cameraPicture(const cv::Mat& image, double max_depth) {
  cv::Mat picture, scratch;
  cameraPicture(image, max_depth, picture, scratch);
  return picture;
}

cv::Size videoFrameSize(const VideoConfig& config, const PinholeCamera& camera) {
  return {cameraPanelWidth(config, camera) + panelHeight(config),
          panelHeight(config) + even(config.bar_height)};
}

void VideoRenderer::cameraPanel(const VideoScene& scene, cv::Mat panel) {
  if (scene.image.empty() || !scene.camera.valid()) {
    panel.setTo(cv::Scalar(40, 40, 40));
    cv::putText(panel, "no camera image", cv::Point(10, panel.rows / 2), cv::FONT_HERSHEY_SIMPLEX,
                0.6, cv::Scalar(220, 220, 220), 1, cv::LINE_AA);
    return;
  }
  // Scaled first, drawn after: the lines stay sharp and cost the small image's pixels.
  const bool depth = isDepthImage(scene.image);
  cv::resize(scene.image, depth ? small_ : panel, panel.size(), 0, 0,
             depth ? cv::INTER_NEAREST : cv::INTER_AREA);
  if (depth) {  // units to metres after the (nearest-pixel) resize: the small image's pixels
    depthMetres({small_, scene.metres_per_unit}, small_metres_);
    cameraPicture(small_metres_, config_.max_depth, panel, scratch_);
  }
  if (!scene.have_pose) return;
  PinholeCamera camera =
      scaledCamera(scene.camera, static_cast<double>(panel.rows) / scene.camera.height);
  camera.width = panel.cols;
  camera.height = panel.rows;
  drawObstacles(panel, scene.obstacles.obstacles, scene.world_from_camera.inverse(), camera);
}

void VideoRenderer::bevPanel(const VideoScene& scene, cv::Mat panel) {
  BevScene bev;
  const Eigen::Vector3d at = scene.world_from_body.translation();
  const Eigen::Vector3d half(config_.bev_range, config_.bev_range, 1.0);
  bev.bounds = Box3::fromMinMax(at - half, at + half);
  if (scene.cloud) {  // every k-th point: a few thousand fill the small square as well
    const std::size_t step = 1 + scene.cloud->size() / kBevPoints;
    bev.cloud.reserve(scene.cloud->size() / step + 1);
    for (std::size_t i = 0; i < scene.cloud->size(); i += step)
      bev.cloud.push_back((*scene.cloud)[i]);
  }
  bev.obstacles = scene.obstacles;
  bev.robot = scene.world_from_body;
  // renderBev adds a 30 px margin on each side: aim its square at the panel's size.
  const double ppm = std::max(1.0, (panel.rows - 60.0) / (2.0 * config_.bev_range));
  renderBev(bev, ppm, bev_);
  if (bev_.size() == panel.size())
    bev_.copyTo(panel);
  else
    cv::resize(bev_, panel, panel.size(), 0, 0, cv::INTER_AREA);
}

const cv::Mat& VideoRenderer::render(const VideoScene& scene) {
  const cv::Size size = videoFrameSize(config_, scene.camera);
  frame_.create(size, CV_8UC3);  // kept from frame to frame: no allocation (page faults) each
  const int height = panelHeight(config_), width = cameraPanelWidth(config_, scene.camera);
  cameraPanel(scene, frame_(cv::Rect(0, 0, width, height)));
  bevPanel(scene, frame_(cv::Rect(width, 0, size.width - width, height)));
  cv::Mat bar = frame_(cv::Rect(0, height, size.width, size.height - height));
  bar.setTo(cv::Scalar(30, 30, 30));
  const int filled =
      static_cast<int>(std::lround(std::clamp(scene.progress, 0.0, 1.0) * size.width));
  cv::rectangle(bar, cv::Rect(0, 2, filled, bar.rows - 4), cv::Scalar(50, 140, 50), cv::FILLED);
  cv::putText(bar, scene.title, cv::Point(6, bar.rows - 5), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return frame_;
}

cv::Mat renderVideoFrame(const VideoScene& scene, const VideoConfig& config) {
  VideoRenderer renderer(config);
  return renderer.render(scene).clone();
}

}  // namespace lvdot
