#pragma once
// `--record FILE`: a run's results as a file of messages on the input's stamps, for RViz or
// Foxglove. What goes in and when is decided here; how it is written (a ROS1 bag, or ROS 2
// messages in an MCAP) by a RecordBackend.
#include <memory>
#include <string>

#include "lvdot/core/rig.hpp"
#include "lvdot/io/result_sink.hpp"
#include "lvdot/viz/camera_shots.hpp"

namespace lvdot {

// One results file. Calls come in the order of the run, each stream in its stamp order; the
// streams are interleaved as the run produced them (output frames lag the input).
class RecordBackend {
 public:
  virtual ~RecordBackend() = default;
  // The odometry and LiDAR scans as they were read (the scan in the LiDAR's frame). The
  // first call also writes the rig's transforms (tf_static).
  virtual void input(const SensorMessage& message) = 0;
  // An output frame: the obstacles and their markers (boxes, ids, velocities, trails).
  virtual void obstacles(const ObstacleFrame& frame) = 0;
  // The primary camera's picture (BGR) with the tracks drawn in, in its color frame
  // (`depth` false) or depth frame (true).
  virtual void image(const ColorImage& picture, bool depth) = 0;
  virtual void close() = 0;
  virtual std::string path() const = 0;
};

struct RecorderConfig {
  CameraShotsConfig shots;  // the camera images drawn into (shots.images false: none)
  double max_depth = 8.0;   // m, the depth colour map's far end
  // The pictures' size relative to the camera's: half keeps a bag of 640 × 480 pictures at
  // a quarter of the bytes (a quarter of the input bag's size for depth), and --record
  // within 20 % of a run's time.
  double image_scale = 0.5;
};

// A ResultSink writing through `backend`: input odometry and scans at once, each output
// frame's obstacles, and each camera shot's picture once its tracks are known.
std::unique_ptr<ResultSink> makeResultRecorder(std::unique_ptr<RecordBackend> backend,
                                               const RecorderConfig& config, const SensorRig& rig);

}  // namespace lvdot
