#pragma once
// The LV-DOT pipeline: stamped sensor messages in, tracked obstacles out, with per-stage
// timings. It composes the stages; it owns no I/O and no timers.
//
// Messages go first to the Synchronizer, which holds them until a frame is complete: a
// fusion tick (a LiDAR scan; a depth frame in camera mode) with each camera's nearest depth
// frame and 2D boxes, every message with its body pose. A frame's detectors run side by
// side (LiDAR on this thread, depth and color on their own), then fusion and tracking.
// Between LiDAR ticks each depth frame's stamp also gets an output frame, the tracks
// carried forward, so the output runs at least at the camera's rate.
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
  // Conditions worth one log line each (a stream gone quiet, stamps far off): see
  // Synchronizer::takeNotes.
  std::vector<std::string> takeNotes() { return sync_.takeNotes(); }
  const FrameSnapshot& last() const { return last_; }
  // Scans with per-point times moved point by point (lidar.deskew), and their points left
  // at the scan's pose for want of a body pose at their time.
  const DeskewCounters& deskew() const { return deskew_; }
  Mode mode() const { return mode_; }

 private:
  struct Detected {                // one frame's detector results, each part written by one stage
    std::vector<Detection> lidar;  // and the LiDAR's cloud and viewpoint
    Cloud cloud;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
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
  void detectDepth(const SyncFrame& frame, Detected& out, StageTimings& timings);
  std::vector<CameraView> viewsOf(const SyncFrame& frame, StageTimings& timings);
  std::vector<Detection> fuseFrame(Detected& detected);

  Config config_;
  Mode mode_;
  SensorRig rig_;
  Synchronizer sync_;
  LidarDetector lidar_;
  VisualDepthDetector depth_;
  std::unique_ptr<Detector2D> color_;
  Tracker tracker_;
  ObstacleFrame last_output_;
  bool have_output_ = false;
  StageTimings timings_;
  PipelineCounters counters_;
  DeskewCounters deskew_;
  FrameSnapshot last_;
};

}  // namespace lvdot
