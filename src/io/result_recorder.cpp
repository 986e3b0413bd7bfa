#include "lvdot/io/result_recorder.hpp"

#include <opencv2/imgproc.hpp>

#include "lvdot/core/depth_pixels.hpp"
#include "lvdot/viz/box_projection.hpp"
#include "lvdot/viz/video_frame.hpp"

namespace lvdot {

namespace {

class ResultRecorder : public ResultSink {
 public:
  ResultRecorder(std::unique_ptr<RecordBackend> backend, const RecorderConfig& config,
                 const SensorRig& rig)
      : backend_(std::move(backend)), config_(config), shots_(config.shots) {
    const auto i = static_cast<std::size_t>(config.shots.camera);
    if (config.shots.images && i < rig.cameras.size()) {
      const CameraRig& cam = rig.cameras[i];
      camera_ = scaledCamera(config.shots.color ? cam.color : cam.depth, config.image_scale);
      body_from_camera_ = config.shots.color ? cam.body_from_color : cam.body_from_depth;
    }
  }

  bool takes(const SensorMessage& message) const override {
    return std::holds_alternative<LidarScan>(message) ||
           (camera_.valid() ? shots_.takes(message) : std::holds_alternative<OdometryMsg>(message));
  }
  void message(const SensorMessage& message, double progress) override {
    if (std::holds_alternative<OdometryMsg>(message) || std::holds_alternative<LidarScan>(message))
      backend_->input(message);
    if (!camera_.valid()) return;
    shots_.message(message, progress);
    write(shots_.take());
  }
  void frame(const ObstacleFrame& frame, std::shared_ptr<const Cloud> cloud) override {
    backend_->obstacles(frame);
    if (!camera_.valid()) return;
    shots_.frame(frame, std::move(cloud));
    write(shots_.take());
  }
  void finish() override {
    if (camera_.valid()) write(shots_.flush());
    backend_->close();
  }

 private:
  void write(const std::vector<CameraShot>& shots) {
    for (const CameraShot& shot : shots) {
      ColorImage picture;
      picture.stamp = shot.stamp;
      picture.camera = config_.shots.camera;
      // Scaled first, drawn after: sharp lines, fewer pixels to colour. The buffers are kept
      // (the backend has written the picture when image() returns): no page faults each.
      const bool depth = isDepthImage(shot.image);
      cv::resize(shot.image, small_, cv::Size(camera_.width, camera_.height), 0, 0,
                 depth ? cv::INTER_NEAREST : cv::INTER_AREA);
      if (depth) depthMetres({small_, shot.metres_per_unit}, metres_);  // after: fewer pixels
      cameraPicture(depth ? metres_ : small_, config_.max_depth, picture_, scratch_);
      picture.image = picture_;
      if (shot.world_from_body)
        drawObstacles(picture.image, shot.obstacles.obstacles,
                      (*shot.world_from_body * body_from_camera_).inverse(), camera_);
      backend_->image(picture, !config_.shots.color);
    }
  }

  std::unique_ptr<RecordBackend> backend_;
  RecorderConfig config_;
  CameraShots shots_;
  PinholeCamera camera_;  // invalid: no pictures
  Pose body_from_camera_ = Pose::Identity();
  cv::Mat small_, metres_, picture_, scratch_;
};

}  // namespace

std::unique_ptr<ResultSink> makeResultRecorder(std::unique_ptr<RecordBackend> backend,
                                               const RecorderConfig& config, const SensorRig& rig) {
  return onOwnThread(std::make_unique<ResultRecorder>(std::move(backend), config, rig));
}

}  // namespace lvdot
