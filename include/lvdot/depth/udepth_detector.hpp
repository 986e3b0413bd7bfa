#pragma once
// The U-depth detector (paper §III-B, after Oleynikova et al., ICRA 2015): depth image →
// U-depth map → obstacle cells → line grouping → height by depth continuity → 2D box in
// the depth image → whole-object 3D box in the world.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "lvdot/core/box.hpp"
#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/depth/udepth_config.hpp"
#include "lvdot/depth/udepth_regions.hpp"
#include "lvdot/detection/whole_box.hpp"

namespace lvdot {

struct UDepthResult {
  std::vector<Detection> detections;  // world frame, sources = kFromDepth
  // Per detection, its box in the depth image (pixel edges): the height search's box of the
  // region, or for the two parts of a split region the box of each part's sampled pixels.
  std::vector<Box2> image_boxes;
  std::vector<int> region_of;         // per detection: the index of its region in `regions`
  std::vector<UDepthRegion> regions;  // every region of the U-map (depth spans tightened),
                                      // rejected ones included
  cv::Mat umap;                       // smoothed U-map (CV_32FC1, bins × columns) if keep_map
};

class UDepthDetector {
 public:
  explicit UDepthDetector(const UDepthConfig& config, const WholeBoxConfig& box_config)
      : config_(config), box_config_(box_config) {}

  // `world_from_camera` is the depth camera's (optical frame) pose at the frame's stamp.
  // A frame that is not CV_32FC1 or CV_16UC1 of the camera's size, or an invalid camera, gives an
  // empty result.
  UDepthResult detect(const DepthFrame& frame, const PinholeCamera& camera,
                      const Pose& world_from_camera) const;

  const UDepthConfig& config() const { return config_; }

 private:
  UDepthConfig config_;
  WholeBoxConfig box_config_;
};

}  // namespace lvdot
