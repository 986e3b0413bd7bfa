#pragma once
// The LV-DOT pipeline: stamped sensor messages in, tracked obstacles out, with per-stage
// timings. It composes the stages; it owns no I/O, threads or timers.
//
// Multi-rate input is fused by stamp. Each sensor message first waits for the body pose at
// its stamp and then goes through its detector (LiDAR, visual depth, color). The results
// meet at fusion ticks — each LiDAR scan (each depth frame in camera mode) — that wait
// `sync_window` of input time for camera results of a close stamp. Between LiDAR ticks,
// each depth frame's stamp also gets an output frame, the tracks carried forward, so the
// output runs at least at the camera's rate.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lvdot/color/detector_2d.hpp"
#include "lvdot/config.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/core/timing.hpp"
#include "lvdot/depth/visual_depth_detector.hpp"
#include "lvdot/fusion/fusion.hpp"
#include "lvdot/lidar/deskew.hpp"
#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/pipeline/pipeline_state.hpp"
#include "lvdot/tracking/tracker.hpp"

namespace lvdot {

enum class Mode { kLidar, kCamera, kFused };
// "lidar", "camera", "fused"; throws std::invalid_argument for anything else.
Mode parseMode(const std::string& name);
std::string toString(Mode mode);

class Pipeline {
 public:
  // `color` runs on ColorImage messages (null: color images are counted and ignored;
  // Detections2D messages from a replay or the simulator are used either way).
  Pipeline(const Config& config, Mode mode, std::unique_ptr<Detector2D> color = nullptr);

  // Throws std::invalid_argument when the mode needs a camera and the rig has none.
  // Feeds one message; messages should come in stamp order. Returns the obstacle frames
  // completed. Throws std::invalid_argument for a camera index the rig does not have or a
  // color image whose size differs from its camera's intrinsics (and DepthFormatError for
  // such a depth frame).
  std::vector<ObstacleFrame> process(const SensorMessage& message);
  // Processes whatever still waits (end of input).
  std::vector<ObstacleFrame> flush();

  const StageTimings& timings() const { return timings_; }
  const PipelineCounters& counters() const { return counters_; }
  const FrameSnapshot& last() const { return last_; }
  // Scans with per-point times moved point by point (lidar.deskew), and their points left
  // at the scan's pose for want of a body pose at their time.
  const DeskewCounters& deskew() const { return deskew_; }
  Mode mode() const { return mode_; }

 private:
  struct Tick {  // a frame of detections waiting for its fusion
    double stamp = 0.0;
    Pose body = Pose::Identity();
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::vector<Detection> detections;
    Cloud cloud;
  };
  struct VisualFrame {  // a depth frame's boxes, for the tick nearest in stamp
    double stamp = 0.0;
    int camera = 0;
    std::vector<Detection> detections;
  };
  struct BoxesFrame {  // a color frame's person boxes with the camera's pose
    double stamp = 0.0;
    int camera = 0;
    CameraView view;
  };
  struct StreamStamps {  // each camera's last stamps, for the out-of-order check
    double depth = -1e300, color = -1e300;
  };

  void drain(bool all, std::vector<ObstacleFrame>& out);
  void runDetector(const SensorMessage& msg);
  // The body pose at a sensor message's stamp, or none — counted as out of order (stamp
  // not after `last`, the stream's previous one) or as without a pose; advances `last`.
  std::optional<Pose> poseFor(double stamp, double& last, long& out_of_order, long& no_pose) const;
  void detectLidar(const LidarScan& scan);
  LidarScan deskewed(const LidarScan& scan, const Pose& world_from_lidar);
  void detectDepth(const DepthFrame& frame);
  void detectColor(const ColorImage& image);
  void addBoxes(const Detections2D& boxes);
  ObstacleFrame fuseAndTrack(Tick tick);
  void checkCamera(const SensorMessage& message) const;
  std::vector<Detection> visualNear(double stamp, int skip_camera);
  std::vector<CameraView> viewsNear(double stamp) const;
  void emitCameraTicks(double before, std::vector<ObstacleFrame>& out);
  bool tickReady(const Tick& tick, bool all) const;

  Config config_;
  Mode mode_;
  SensorRig rig_;
  LidarDetector lidar_;
  VisualDepthDetector depth_;
  std::unique_ptr<Detector2D> color_;
  Tracker tracker_;
  PoseBuffer poses_;
  std::deque<SensorMessage> waiting_;  // sensor messages waiting for their pose
  std::deque<Tick> ticks_;             // detections waiting for their fusion tick
  std::deque<VisualFrame> visual_;     // recent depth results (fused mode), bounded
  std::deque<BoxesFrame> boxes_;       // recent 2D boxes, bounded
  std::deque<double> camera_ticks_;    // primary depth stamps still owed an output frame
  ObstacleFrame last_output_;
  bool have_output_ = false;
  double newest_stamp_ = -1e300;  // the input's progress
  double last_scan_stamp_ = -1e300;
  std::vector<StreamStamps> camera_stamps_;  // per camera
  StageTimings timings_;
  PipelineCounters counters_;
  DeskewCounters deskew_;
  FrameSnapshot last_;
};

}  // namespace lvdot
