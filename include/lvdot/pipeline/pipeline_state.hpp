#pragma once
// What the pipeline reports besides obstacles: counts for a run's summary and the last
// frame's intermediate results for debug pictures.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/depth/udepth_detector.hpp"

namespace lvdot {

// What the run saw and skipped, for its summary.
struct PipelineCounters {
  long odometry = 0, odometry_rejected = 0;  // rejected: out of order or non-finite
  long scans = 0, scans_processed = 0, scans_no_pose = 0, scans_out_of_order = 0;
  long non_finite_points = 0;
  long depth_frames = 0, depth_processed = 0, depth_no_pose = 0, depth_out_of_order = 0;
  long color_images = 0, color_images_undetected = 0;  // undetected: no color detector
  long boxes_frames = 0, boxes_processed = 0, boxes_no_pose = 0, boxes_out_of_order = 0;
  long ticks_with_visual = 0, ticks_with_boxes = 0;  // fusion ticks that had camera data
  long visual_fused = 0, visual_dropped = 0, visual_kept = 0, splits = 0, persons = 0;
  long frames_out = 0, frames_extrapolated = 0;
  long floor_fits = 0, floor_misses = 0;  // pipeline.floor auto: ticks with / without a fit
};

// The last processed depth frame's intermediate results, for debug pictures.
struct DepthSnapshot {
  double stamp = 0.0;
  cv::Mat depth;  // the image (CV_32FC1 metres or CV_16UC1 units, as DepthFrame)
  Pose world_from_camera = Pose::Identity();
  std::vector<Detection> dbscan;    // the DBSCAN detector's boxes
  UDepthResult udepth;              // the U-depth detector's boxes, regions and map
  std::vector<Detection> ensemble;  // what the ensemble kept
  float metres_per_unit = 0.0f;     // CV_16UC1's scale (DepthFrame::metres_per_unit)
};

// The last fusion tick (LiDAR scan or, in camera mode, depth frame).
struct FrameSnapshot {
  double stamp = 0.0;
  Pose body = Pose::Identity();
  Cloud cloud;                        // filtered world cloud
  std::vector<Detection> detections;  // after fusion
  ObstacleFrame obstacles;
  DepthSnapshot depth;  // the newest depth frame's (empty in LiDAR mode)
};

}  // namespace lvdot
