#include "video_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lvdot/media/codecs.hpp"
#include "lvdot/viz/bev.hpp"

namespace lvdot::cli {

namespace {

// MPEG-4 part 2: in Debian's ffmpeg, fast to encode, read by every player.
constexpr int kFourcc = media::fourcc('m', 'p', '4', 'v');
// Frames held back to measure the frame rate before the file is opened.
constexpr std::size_t kRateFrames = 10;

class VideoSink : public ResultSink {
 public:
  VideoSink(const VideoOptions& options, const SensorRig& rig)
      : options_(options), shots_(options.shots), renderer_(options.frame) {
    if (options_.shots.images &&
        static_cast<std::size_t>(options_.shots.camera) < rig.cameras.size()) {
      const CameraRig& cam = rig.cameras[static_cast<std::size_t>(options_.shots.camera)];
      camera_ = options_.shots.color ? cam.color : cam.depth;
      body_from_camera_ = options_.shots.color ? cam.body_from_color : cam.body_from_depth;
    }
    size_ = videoFrameSize(options_.frame, camera_);
    // Opened once now, so a path that cannot be written stops the run before it starts.
    if (!open(15.0)) fail("cannot create it");
    writer_.reset();
  }

  bool takes(const SensorMessage& message) const override { return shots_.takes(message); }
  void message(const SensorMessage& message, double progress) override {
    shots_.message(message, progress);
    write(shots_.take());
  }
  void frame(const ObstacleFrame& frame, std::shared_ptr<const Cloud> cloud) override {
    shots_.frame(frame, std::move(cloud));
    write(shots_.take());
  }
  void finish() override {
    write(shots_.flush());
    start();
    writer_.reset();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("--video " + options_.path + ": " + what +
                             " (OpenCV's VideoWriter, ffmpeg, fourcc mp4v; give a .mp4, .avi "
                             "or .mkv in a folder that exists)");
  }
  bool open(double fps) {
    writer_ = media::openVideo(options_.path, kFourcc, fps, size_);
    return writer_ != nullptr;
  }
  // Opens the file at the rate of the frames held back, and writes them.
  void start() {
    if (started_) return;
    started_ = true;
    std::vector<double> steps;
    for (std::size_t i = 1; i < stamps_.size(); ++i)
      if (stamps_[i] > stamps_[i - 1]) steps.push_back(stamps_[i] - stamps_[i - 1]);
    double fps = 15.0;  // a single frame: any rate
    if (!steps.empty()) {
      std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
      fps = std::clamp(1.0 / steps[steps.size() / 2], 1.0, 120.0);
    }
    if (!open(std::round(fps * 100.0) / 100.0)) fail("cannot create it");
    for (const cv::Mat& f : held_) put(f);
    held_.clear();
  }
  void put(const cv::Mat& frame) {
    writer_->write(frame);
    ++frames_;
  }
  void write(const std::vector<CameraShot>& shots) {
    for (const CameraShot& shot : shots) {
      if (first_stamp_ < 0) first_stamp_ = shot.stamp;
      const cv::Mat& f = render(shot);
      if (!options_.still.empty() && !still_written_ && shot.stamp >= options_.still_stamp) {
        writeImage(options_.still, f);
        still_written_ = true;
      }
      if (started_) {
        put(f);
        continue;
      }
      stamps_.push_back(shot.stamp);
      held_.push_back(f.clone());  // the renderer draws the next frame into the same buffer
      if (held_.size() > kRateFrames) start();
    }
  }
  const cv::Mat& render(const CameraShot& shot) {
    VideoScene scene;
    scene.image = shot.image;
    scene.metres_per_unit = shot.metres_per_unit;
    scene.camera = camera_;
    scene.have_pose = shot.world_from_body.has_value();
    if (shot.world_from_body) {
      scene.world_from_body = *shot.world_from_body;
      scene.world_from_camera = *shot.world_from_body * body_from_camera_;
    }
    scene.obstacles = shot.obstacles;
    scene.cloud = shot.cloud;
    scene.progress = shot.progress;
    int dynamic = 0;
    for (const Obstacle& o : shot.obstacles.obstacles) dynamic += o.dynamic ? 1 : 0;
    char title[160];
    std::snprintf(title, sizeof title, "%st = %.2f s, %zu tracks (%d dynamic)",
                  options_.title.c_str(), shot.stamp - first_stamp_,
                  shot.obstacles.obstacles.size(), dynamic);
    scene.title = title;
    return renderer_.render(scene);
  }

  VideoOptions options_;
  CameraShots shots_;
  VideoRenderer renderer_;
  PinholeCamera camera_;  // invalid: no camera images
  Pose body_from_camera_ = Pose::Identity();
  cv::Size size_;
  std::unique_ptr<media::VideoOutput> writer_;
  bool started_ = false;
  bool still_written_ = false;
  std::vector<double> stamps_;
  std::vector<cv::Mat> held_;
  double first_stamp_ = -1.0;
  long frames_ = 0;
};

}  // namespace

std::unique_ptr<ResultSink> makeVideoSink(const VideoOptions& options, const SensorRig& rig) {
  if (options.path.empty()) throw std::invalid_argument("--video needs a file name");
  return onOwnThread(std::make_unique<VideoSink>(options, rig));
}

}  // namespace lvdot::cli
