#pragma once
// sensor_msgs/Image ↔ lvdot::DepthFrame and lvdot::ColorImage.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lvdot/core/types.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// A sensor_msgs/Image's fields, its pixels left where they are: in a message, or in a
// bag's chunk (images are most of a bag's bytes; they are decoded straight from there).
struct ImageView {
  double stamp = 0.0;
  std::string encoding;
  std::uint32_t width = 0, height = 0, step = 0;
  bool big_endian = false;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

ImageView viewOf(const msg::Image& image);

// 16UC1 (units of `depth_scale` metres) or 32FC1 (metres) through decodeDepth; its
// DepthFormatError comes back as a ConversionError naming `topic`. `into`: as decodeDepth's.
DepthFrame toDepthFrame(const ImageView& image, const std::string& topic,
                        double depth_scale = kDefaultDepthScale, cv::Mat into = {});
DepthFrame toDepthFrame(const msg::Image& image, const std::string& topic,
                        double depth_scale = kDefaultDepthScale);

// rgb8 or bgr8, rows `step` bytes apart, to a CV_8UC3 BGR image. Throws ConversionError
// naming `topic` and the encoding for any other encoding, and for a bad size, step or
// data length.
ColorImage toColorImage(const ImageView& image, const std::string& topic);
ColorImage toColorImage(const msg::Image& image, const std::string& topic);

// 16UC1 millimetres, rounded; no return (0, NaN, negative) and depths beyond 65.535 m
// become 0 (a CV_16UC1 frame's units through their metres). Throws ConversionError
// unless the frame is CV_32FC1, or CV_16UC1 with a positive metres_per_unit.
msg::Image toDepthImage(const DepthFrame& frame, const std::string& frame_id);

// bgr8, unpadded. Throws ConversionError unless the image is CV_8UC3.
msg::Image toColorMessage(const ColorImage& image, const std::string& frame_id);

}  // namespace lvdot::ros1
