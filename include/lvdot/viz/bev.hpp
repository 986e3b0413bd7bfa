#pragma once
// A bird's-eye picture of one frame: points, static structure, truth and tracked boxes
// (coloured static or dynamic), track ids and velocity arrows.
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "lvdot/core/pose.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

struct BevScene {
  Box3 bounds;                     // world region to draw (only x, y are used)
  std::vector<Box3> structure;     // static geometry, drawn as grey outlines (may be empty)
  Cloud cloud;                     // world points
  std::vector<TruthObject> truth;  // drawn as green outlines
  ObstacleFrame obstacles;         // red = dynamic, blue = static
  Pose robot = Pose::Identity();
  std::string title;
};

// Renders the scene, `pixels_per_metre` at the given scale (image size follows the bounds).
cv::Mat renderBev(const BevScene& scene, double pixels_per_metre = 60.0);
// The same into `image`, reallocated only when its size differs (a video's frames).
void renderBev(const BevScene& scene, double pixels_per_metre, cv::Mat& image);
// Renders and writes a PNG; throws std::runtime_error naming the path if it cannot.
void writeBev(const std::string& path, const BevScene& scene);
// Writes any picture as PNG; throws std::runtime_error naming the path if it cannot.
void writeImage(const std::string& path, const cv::Mat& image);

}  // namespace lvdot
