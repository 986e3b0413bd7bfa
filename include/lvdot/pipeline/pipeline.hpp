#pragma once
// The LV-DOT pipeline: stamped sensor messages in, tracked obstacles out, with per-stage
// timings. It composes the stages; it owns no I/O and no timers.
//
// Messages go first to the Synchronizer, which holds them until a frame is complete: a
// fusion tick (a LiDAR scan; a depth frame in camera mode) with each camera's nearest depth
// frame and 2D boxes, every message with its body pose. A frame's detectors (LiDAR, depth,
// color) run side by side on a small pool of threads (pipeline.threads; 1: one after the
// other on the caller's), then fusion and tracking; the output is the same either way.
// Between LiDAR ticks each depth frame's stamp also gets an output frame, the tracks
// carried forward, so the output runs at least at the camera's rate.
//
// Detection and fusion run in the floor's frame: the world shifted in z so that the floor
// (pipeline.floor: fixed at rig.floor_z, or fitted per tick, core/floor.hpp) is at z = 0,
// so every detector's height band is a height above the floor. Their boxes and points are
// shifted back into the world before tracking.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lvdot/color/detector_2d.hpp"
#include "lvdot/config.hpp"
#include "lvdot/core/floor.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/core/timing.hpp"
#include "lvdot/core/worker_pool.hpp"
#include "lvdot/depth/visual_depth_detector.hpp"
#include "lvdot/fusion/fusion.hpp"
#include "lvdot/lidar/deskew.hpp"
#include "lvdot/lidar/lidar_detector.hpp"
#include "lvdot/lidar/scan_window.hpp"
#include "lvdot/pipeline/mode.hpp"
#include "lvdot/pipeline/pipeline_state.hpp"
#include "lvdot/pipeline/sync_frame.hpp"
#include "lvdot/pipeline/synchronizer.hpp"
#include "lvdot/tracking/tracker.hpp"

namespace lvdot {

class Pipeline {
 public:
  // `color` runs on ColorImage messages (null: color images are counted and ignored;
  // Detections2D messages from a replay or the simulator are used either way).
  Pipeline(const Config& config, Mode mode, std::unique_ptr<Detector2D> color = nullptr);

  // Throws std::invalid_argument when the mode needs a camera and the rig has none.
  // Feeds one message: each stream in its own stamp order, streams interleaved in any
  // order (the Synchronizer waits for them). Returns the obstacle frames completed. Throws
  // std::invalid_argument for a camera index the rig does not have or a color image whose size
  // differs from its camera's intrinsics (and DepthFormatError for such a depth frame).
  std::vector<ObstacleFrame> process(const SensorMessage& message);
  // Processes whatever still waits (end of input).
  std::vector<ObstacleFrame> flush();
  // One complete frame: a tick's detections fused and tracked, or the tracks carried to a
  // carry's stamp (nothing before the first tick). process() calls it for every frame the
  // Synchronizer releases; a shell with its own Synchronizer may call it directly.
  std::optional<ObstacleFrame> step(SyncFrame frame);

  const StageTimings& timings() const { return timings_; }
  // The message counts, with what the Synchronizer skipped.
  PipelineCounters counters() const;
  const SyncCounters& sync() const { return sync_.counters(); }
  // What waits in the Synchronizer (Synchronizer::queued and poses); nothing waits after it.
  const Synchronizer& synchronizer() const { return sync_; }
  // Conditions worth one log line each (a stream gone quiet, stamps far off: see
  // Synchronizer::takeNotes; the first tick with no floor in view).
  std::vector<std::string> takeNotes();
  // The floor height (world z) the last tick used.
  double floorHeight() const { return floor_z_; }
  const FrameSnapshot& last() const { return last_; }
  // Scans with per-point times moved point by point (lidar.deskew), and their points left
  // at the scan's pose for want of a body pose at their time.
  const DeskewCounters& deskew() const { return deskew_; }
  Mode mode() const { return mode_; }
  // Threads the detectors run on (pipeline.threads resolved: 1 = single-threaded).
  int threads() const { return pool_->threads(); }

 private:
  struct Detected {                // one frame's detector results, each part written by one stage
    std::vector<Detection> lidar;  // and the LiDAR's cloud and viewpoint
    Cloud cloud;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Matrix3d lidar_rotation = Eigen::Matrix3d::Identity();
    std::vector<Detection> primary;  // camera mode: the tick's own depth frame, its cloud...
    Cloud depth_cloud;
    Eigen::Vector3d depth_origin = Eigen::Vector3d::Zero();
    std::vector<Detection> visual;  // the other depth frames' boxes
    bool any_visual = false;
    std::vector<CameraView> views;
  };

  bool wanted(const SensorMessage& message);
  void checkCamera(const SensorMessage& message) const;
  ObstacleFrame tick(SyncFrame& frame);
  void detectLidar(const SyncFrame& frame, Detected& out, StageTimings& timings);
  LidarDetections detectScan(const LidarScan& scan, const Pose& world_from_lidar);
  void detectDepth(const SyncFrame& frame, Detected& out, StageTimings& timings);
  std::vector<CameraView> viewsOf(const SyncFrame& frame, StageTimings& timings);
  std::vector<Detection> fuseFrame(Detected& detected);
  double estimateFloor(const SyncFrame& frame);

  Config config_;
  Mode mode_;
  SensorRig rig_;
  Synchronizer sync_;
  LidarDetector lidar_;
  ScanWindow lidar_window_;  // the scans of lidar.integration_s, for detectScan
  VisualDepthDetector depth_;
  std::unique_ptr<Detector2D> color_;
  Tracker tracker_;
  ObstacleFrame last_output_;
  bool have_output_ = false;
  StageTimings timings_;
  PipelineCounters counters_;
  DeskewCounters deskew_;
  FrameSnapshot last_;
  FloorEstimator floor_;
  double floor_z_ = 0.0;                      // the tick's floor, world z
  Pose floor_from_world_ = Pose::Identity();  // the shift by -floor_z_
  std::vector<std::string> notes_;            // the pipeline's own
  bool floor_noted_ = false;
  Cloud floor_samples_;               // the fit's input, reused between ticks
  std::unique_ptr<WorkerPool> pool_;  // the detectors' threads, started once
};

}  // namespace lvdot
