#pragma once
// What the Synchronizer hands the pipeline: one instant's sensor data, complete (every
// stream the mode needs has passed its stamp, or was waited for long enough) and with the
// body pose at each message's stamp.
#include <optional>
#include <vector>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

// A message with the body's pose in the world at its stamp.
template <class Message>
struct Posed {
  Message message;
  Pose world_from_body = Pose::Identity();
};

struct SyncFrame {
  // kTick: detections are made, fused and tracked — a LiDAR scan, or in camera mode the
  // primary camera's depth frame. kCarry: a primary depth frame between LiDAR ticks (fused
  // mode): its stamp gets an output frame with the tracks carried forward, so the output
  // runs at least at the camera's rate.
  enum class Kind { kTick, kCarry };
  Kind kind = Kind::kTick;
  double stamp = 0.0;
  Pose world_from_body = Pose::Identity();  // at `stamp` (identity for a carry)
  std::optional<LidarScan> scan;            // the tick's scan (LiDAR and fused modes)
  PoseBuffer sweep_poses;                   // body poses over the scan's sweep (deskew)
  // Per camera at most one of each: the depth frame nearest the stamp within
  // pipeline.max_visual_gap (in camera mode camera 0's is the tick itself), and the 2D boxes
  // — or the color image to detect them in — nearest within pipeline.boxes_lifetime.
  std::vector<Posed<DepthFrame>> depth;
  std::vector<Posed<Detections2D>> boxes;
  std::vector<Posed<ColorImage>> color;
};

}  // namespace lvdot
