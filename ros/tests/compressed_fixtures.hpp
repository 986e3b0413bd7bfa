#pragma once
// Shared by the compressed-image tests: the image_transport topics and test images.
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "lvdot/core/types.hpp"

namespace lvdot::ros1::testing {

inline const std::string kDepthTopic = "/camera/depth/image_rect_raw/compressedDepth";
inline const std::string kColorTopic = "/camera/color/image_raw/compressed";

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Depths 0.3…9.9 m with holes (0) and a NaN, as a depth camera gives them.
inline DepthFrame depthFrame(int width, int height, std::uint32_t seed) {
  DepthFrame frame;
  frame.stamp = 1700000000.0666667;
  frame.depth.create(height, width, CV_32FC1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> z(0.3f, 9.9f);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) frame.depth.at<float>(v, u) = (u + v) % 7 == 0 ? 0.0f : z(rng);
  frame.depth.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();
  return frame;
}

// A smooth scene (gradients and a disc), the kind of content jpeg is made for.
inline ColorImage colorImage(int width, int height) {
  ColorImage color;
  color.stamp = 1700000000.5;
  color.image.create(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const bool disc = std::hypot(u - width / 2, v - height / 2) < height / 4;
      color.image.at<cv::Vec3b>(v, u) = {static_cast<std::uint8_t>(255 * u / width),
                                         static_cast<std::uint8_t>(255 * v / height),
                                         static_cast<std::uint8_t>(disc ? 220 : 40)};
    }
  return color;
}

}  // namespace lvdot::ros1::testing
