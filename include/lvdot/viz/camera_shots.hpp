#pragma once
// Pairs a camera's images with the run's output: each image of one stream (a camera's color,
// or its depth) gets the tracks of the newest output frame at or before its stamp and the
// body pose at its stamp — what the video and the results bag draw, at the camera's rate.
#include <deque>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "lvdot/core/messages.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

struct CameraShot {
  double stamp = 0.0;
  cv::Mat image;  // CV_8UC3 color or depth (DepthFrame's); empty when the stream has no images
  float metres_per_unit = 0.0f;         // a CV_16UC1 depth image's scale (DepthFrame's)
  double progress = 0.0;                // of the input, when the image was read
  std::optional<Pose> world_from_body;  // none: no pose within max_pose_gap
  ObstacleFrame obstacles;              // empty before the first output frame
  std::shared_ptr<const Cloud> cloud;   // that frame's world cloud (may be null)
};

struct CameraShotsConfig {
  int camera = 0;                  // the camera whose images are taken
  bool color = false;              // its color images, else its depth frames
  bool images = true;              // false (no camera stream): one shot per output frame, no image
  double max_pose_gap = 0.1;       // s, as pipeline.max_pose_gap
  std::optional<Pose> fixed_body;  // the body pose at every stamp (`--static`)
};

class CameraShots {
 public:
  explicit CameraShots(CameraShotsConfig config);

  // Odometry and the images of the configured stream; the others are ignored.
  bool takes(const SensorMessage& message) const;
  void message(const SensorMessage& message, double progress);
  void frame(const ObstacleFrame& frame, std::shared_ptr<const Cloud> cloud);
  // The shots whose tracks are known (an output frame at or after their stamp has come), in
  // the order their images came.
  std::vector<CameraShot> take();
  // All that wait (end of input), with the newest tracks before each.
  std::vector<CameraShot> flush();

 private:
  struct Output {
    ObstacleFrame frame;
    std::shared_ptr<const Cloud> cloud;
  };
  CameraShot complete(CameraShot shot) const;

  CameraShotsConfig config_;
  PoseBuffer poses_;
  std::deque<CameraShot> waiting_;
  std::deque<Output> outputs_;  // the last few seconds of output frames
  std::vector<CameraShot> ready_;
  double progress_ = 0.0;
};

}  // namespace lvdot
