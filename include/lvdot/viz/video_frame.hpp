#pragma once
// One frame of `--video`: the camera's picture with the tracked boxes drawn in, beside the
// bird's-eye view around the robot, over a progress bar.
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

struct VideoConfig {
  // px, of both panels (the camera picture is scaled to it); the encoder's cost grows with
  // the pixels: 240 keeps --video near 20 % of a run's time
  int height = 240;
  double bev_range = 8.0;  // m, half the side of the bird's-eye square around the robot
  double max_depth = 8.0;  // m, the far end of the depth colour map
  int bar_height = 18;     // px, the progress bar (and the title) under the panels
};

// A depth image (CV_32FC1 m) in colour: near white through far dark blue-grey (to
// max_depth), black where there is no return. A BGR image (CV_8UC3) comes back as it is.
cv::Mat cameraPicture(const cv::Mat& image, double max_depth);
// The same into `picture` (reallocated only when its size differs), `scratch` a buffer of
// the caller's kept between calls.
void cameraPicture(const cv::Mat& image, double max_depth, cv::Mat& picture, cv::Mat& scratch);

struct VideoScene {
  cv::Mat image;  // the camera's color (CV_8UC3) or depth (CV_32FC1 or CV_16UC1); may be empty
  float metres_per_unit = 0.0f;  // a CV_16UC1 depth image's scale (DepthFrame's)
  PinholeCamera camera;          // its intrinsics (their size sets the left panel's)
  Pose world_from_camera = Pose::Identity();
  bool have_pose = false;   // false: the picture without boxes (no body pose at its stamp)
  ObstacleFrame obstacles;  // the tracks at (or last before) the image's stamp
  std::shared_ptr<const Cloud> cloud;  // world points for the bird's-eye view (may be null)
  Pose world_from_body = Pose::Identity();
  double progress = 0.0;  // 0…1 of the input
  std::string title;      // on the progress bar
};

// The frame's size for a camera of this image size (even, as encoders want).
cv::Size videoFrameSize(const VideoConfig& config, const PinholeCamera& camera);

// Renders frames of videoFrameSize(config, scene.camera) into buffers it keeps: a video's
// frames cost no allocation each (on this machine the page faults of a fresh frame's
// megabyte took three quarters of its time).
class VideoRenderer {
 public:
  explicit VideoRenderer(VideoConfig config) : config_(config) {}
  // Valid until the next call.
  const cv::Mat& render(const VideoScene& scene);

 private:
  void cameraPanel(const VideoScene& scene, cv::Mat panel);
  void bevPanel(const VideoScene& scene, cv::Mat panel);

  VideoConfig config_;
  cv::Mat frame_, small_, small_metres_, scratch_, bev_;
};

// One frame, its own copy.
cv::Mat renderVideoFrame(const VideoScene& scene, const VideoConfig& config);

}  // namespace lvdot
