#pragma once
// The Synchronizer turns the stream of sensor messages — streams interleaved in any
// order, each in its own stamp order — into complete frames in stamp order: a fusion tick
// (a LiDAR scan; in camera mode the primary depth frame) with each camera's nearest depth
// frame and 2D boxes, every message with its body pose. A frame is released as soon as
// every stream the mode needs has passed its stamp (per-stream watermarks, with the
// stream's period to tell when the nearest message is in), or when the input has gone
// `max_wait` past it; a stream quiet for `silent_after` is not waited for until it speaks
// again. It is the only place where messages wait: the pipeline after it holds no queues.
#include <deque>
#include <string>
#include <vector>

#include "lvdot/config.hpp"
#include "lvdot/core/messages.hpp"
#include "lvdot/pipeline/mode.hpp"
#include "lvdot/pipeline/stream_watermark.hpp"
#include "lvdot/pipeline/sync_frame.hpp"

namespace lvdot {

// What happened to one kind of stream's messages (summed over cameras).
struct StreamCounters {
  long received = 0;
  long out_of_order = 0;  // stamped at or before the stream's previous message
  long no_pose = 0;       // no body pose within pipeline.max_pose_gap of the stamp
  long late = 0;          // arrived after frames past its stamp had been released
  long far_stamp = 0;     // stamp further than pipeline.max_stamp_jump from the input's clock
  long unused = 0;        // camera frames no tick was near enough to use
  long waited_out = 0;    // frames released without this stream after max_wait
  long silences = 0;      // times the stream went quiet for silent_after
};

struct SyncCounters {
  StreamCounters odometry, lidar, depth, color, boxes;
  long ticks = 0, carries = 0;  // frames released
  long epochs = 0;              // times every stream's stamps jumped together (a new clock)
};

class Synchronizer {
 public:
  // `color_detector`: color images are detected (else they are not waited for).
  Synchronizer(const PipelineConfig& config, Mode mode, int cameras, bool deskew,
               bool color_detector);

  // One message; returns the frames it completed, in stamp order. Messages of a kind the
  // mode does not use are counted and dropped.
  std::vector<SyncFrame> push(const SensorMessage& message);
  // End of input: every frame still held, with what there is.
  std::vector<SyncFrame> flush();

  const SyncCounters& counters() const { return counters_; }
  // Conditions met since the last call (a stream gone quiet or back, stamps far from the
  // clock, a new clock), each worth one log line.
  std::vector<std::string> takeNotes();
  // Messages held now (camera and LiDAR queues, far stamps) and body poses buffered: what a
  // soak watches for growth.
  std::size_t queued() const;
  std::size_t poses() const { return poses_.size(); }

 private:
  enum class Kind { kOdometry, kLidar, kDepth, kColor, kBoxes };
  struct Queued {
    SensorMessage message;
    double stamp = 0.0;
    bool used = false;
    bool no_pose = false;  // counted once
  };
  struct Stream {
    Kind kind = Kind::kLidar;
    int camera = 0;
    bool needed = false;  // the mode uses it
    bool silent = false;
    StreamWatermark watermark;
    std::deque<Queued> queue;
  };

  enum class Wait { kPassed, kTimedOut, kWaiting };

  void accept(const SensorMessage& message, std::vector<SyncFrame>& out);
  void release(bool all, std::vector<SyncFrame>& out);
  Wait waitFor(const Stream& s, double t, bool nearest) const;
  Wait waitForPose(double t) const;
  bool tickReady(const Queued& tick);
  void emitTick(Queued tick, std::vector<SyncFrame>& out);
  std::vector<Stream*> membersOf();
  double gapOf(const Stream& s) const;
  const Queued* nearest(Stream& s, double t) const;
  template <class Message>
  bool attach(Stream& s, double t, std::vector<Posed<Message>>& into);
  double poseNeeded(const Queued& tick);
  void trim();
  void updateSilence();
  void dropFar();
  bool newClock() const;
  void startEpoch(std::vector<SyncFrame>& out);
  int streamIndex(const SensorMessage& message) const;
  Stream* streamOf(const SensorMessage& message);
  Stream& tickStream();
  StreamCounters& countersOf(Kind kind);
  std::string nameOf(const Stream& s) const;

  PipelineConfig config_;
  Mode mode_;
  int cameras_;
  bool deskew_;
  bool static_pose_;
  PoseBuffer poses_;
  StreamWatermark odometry_;
  bool odometry_silent_ = false;
  std::vector<Stream> streams_;  // LiDAR, then per camera depth, color, boxes
  double clock_ = 0.0;           // the input's time: the newest accepted sensor stamp
  bool clock_set_ = false;
  double first_stamp_ = 0.0;
  double released_ = -1e300;        // stamp of the newest released frame
  std::vector<SensorMessage> far_;  // messages far from the clock, perhaps a new clock's
  SyncCounters counters_;
  std::vector<std::string> notes_;
};

}  // namespace lvdot
