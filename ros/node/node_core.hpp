#pragma once
// What the node does between the topics and the publishers, without roscpp: learns the rig
// from the first camera_info, sensor frame names and /tf_static (holding the first
// messages until it has them, or for start_wait of stamps), merges replayed 2D boxes
// (det2d.jsonl) in stamp order and feeds one Pipeline, whose Synchronizer waits for each
// stream only as long as its stamps lag. Time is the messages' stamps only (no wall clock,
// no timers), so the same messages in the same order give the same output as `lvdot run`.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/io/det2d_jsonl.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot_ros/msgs.hpp"
#include "lvdot_ros/rig_resolve.hpp"
#include "lvdot_ros/tf_static.hpp"

namespace lvdot::ros1 {

struct NodeOptions {
  Config config;
  Mode mode = Mode::kFused;
  std::string det2d;  // det2d.jsonl to replay ("" none: color images go to YOLO)
  // Before the pipeline starts, the node collects camera_info and /tf_static until every
  // camera the mode uses has its camera_info and a static transform came, or for this long
  // of stamps, holding the sensor messages meanwhile (once, at start-up).
  double start_wait = 0.5;  // s
};

enum class Sensor { kLidar, kDepth, kColor };

class NodeCore {
 public:
  explicit NodeCore(NodeOptions options);

  // Rig facts; the first of each counts. They are used when the pipeline starts (see
  // start_wait); later ones are ignored. `camera` is the index
  // in the configuration's camera list (ignored for the LiDAR; out of range: ignored).
  void setFrame(Sensor sensor, const std::string& frame, int camera = 0);
  void setCamera(Sensor sensor, const PinholeCamera& intrinsics, int camera = 0);
  void setBodyFrame(const std::string& frame);
  void addStatic(const msg::TFMessage& message);  // ConversionError as StaticTransforms::add
  void addStatic(const std::string& parent, const std::string& child, const Pose& pose);

  // One converted sensor message. Returns the obstacle frames it completed.
  std::vector<ObstacleFrame> push(SensorMessage message);
  // End of input: everything still held, then the pipeline's own flush.
  std::vector<ObstacleFrame> flush();

  bool started() const { return pipeline_ != nullptr; }
  const Pipeline* pipeline() const { return pipeline_.get(); }
  double pipelineMs() const { return pipeline_ms_; }  // total time spent in the pipeline
  // Messages dropped for their stamps: late (frames past them had gone out), out of order
  // in their stream, or far from the input's clock.
  long late() const;
  // Conditions the synchronizer met since the last call, one log line each.
  std::vector<std::string> takeSyncNotes();
  long det2dFrames() const { return static_cast<long>(det2d_.size()); }
  // Messages held until the pipeline starts (none once it has).
  std::size_t held() const { return held_.size(); }
  // Notes on how the rig was resolved and on the det2d file, for the log.
  const std::vector<std::string>& notes() const { return notes_; }
  const SensorRig& rig() const { return rig_; }

 private:
  bool rigComplete() const;
  void start();
  void feed(const SensorMessage& message, std::vector<ObstacleFrame>& out);
  void process(const SensorMessage& message, std::vector<ObstacleFrame>& out);

  struct CameraFacts {  // what the topics told of one camera
    std::string depth_frame, color_frame;
    std::optional<PinholeCamera> depth, color;
  };
  CameraFacts* facts(int camera);

  NodeOptions options_;
  std::string lidar_frame_, body_frame_;
  std::vector<CameraFacts> cameras_;  // per configured camera
  StaticTransforms tf_;
  std::vector<SensorMessage> held_;  // until the pipeline starts
  double first_stamp_ = 1e300, newest_stamp_ = -1e300;
  SensorRig rig_;
  std::unique_ptr<Pipeline> pipeline_;
  Det2dReplay det2d_;
  bool color_seen_ = false;
  double pipeline_ms_ = 0.0;
  std::vector<std::string> notes_;
};

}  // namespace lvdot::ros1
