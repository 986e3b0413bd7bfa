#pragma once
// Options of `lvdot run`, and its tracker-only path (--det3d).
#include <string>

namespace lvdot::cli {

struct RunOptions {
  std::string bag, config, det2d, det3d;
  std::string video, record;  // --video FILE, --record FILE (bag runs only)
  int video_height = 240;     // --video-height PX
  std::string mode = "fused";
  std::string out = "lvdot-run";
  bool fixed = false;  // --static: the sensors do not move
  int threads = -1;    // --threads N (bag runs), -1: pipeline.threads of the configuration
  // --det3d only: "lvdot", or "ab3dmot" (the baseline of tracking/baseline_tracker.hpp)
  std::string tracker = "lvdot";
};

// Tracks the boxes of det3d.jsonl (docs/formats.md §3). Boxes in the world frame are used as
// they are; boxes in another frame (the robot's) are moved into the world with the body
// pose at their stamp, read from --bag (odometry only): without a bag that is an error.
int runDet3d(const RunOptions& options);

}  // namespace lvdot::cli
