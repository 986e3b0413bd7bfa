#pragma once
// Tracked 3D boxes drawn into a camera's image: each box's 12 edges projected through the
// camera's intrinsics at its pose, clipped to the half-space in front of the camera and to
// the image, and labelled by id and state.
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

// Colours (BGR) of the states, as the bird's-eye view draws them.
inline const cv::Scalar kDynamicColor(40, 40, 230), kStaticColor(200, 120, 30);

struct Segment2 {
  cv::Point2d a, b;  // pixels
};

// The visible parts of a world box's edges, seen by `camera` at `camera_from_world`: each
// edge is cut where it passes `near` metres in front of the camera (the part behind is
// dropped, a projection there would flip), then clipped to the image. Empty when the box
// lies wholly behind the camera or outside the image.
std::vector<Segment2> projectBoxEdges(const Box3& box_world, const Pose& camera_from_world,
                                      const PinholeCamera& camera, double near = 0.05);

// The intrinsics of the same camera with its image scaled by `scale` (e.g. 0.5: half size).
PinholeCamera scaledCamera(const PinholeCamera& camera, double scale);

// Draws each obstacle with a finite box into `image` (CV_8UC3, the camera's size): its edges
// red when dynamic, blue when static, and "id dyn" / "id static" above its top edge. Returns
// how many obstacles had a visible edge.
int drawObstacles(cv::Mat& image, const std::vector<Obstacle>& obstacles,
                  const Pose& camera_from_world, const PinholeCamera& camera);

}  // namespace lvdot
