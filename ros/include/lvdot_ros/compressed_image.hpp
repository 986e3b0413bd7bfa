#pragma once
// sensor_msgs/CompressedImage (image_transport's `…/compressed` and
// compressed_depth_image_transport's `…/compressedDepth`) ↔ lvdot::DepthFrame and
// lvdot::ColorImage, decoded with OpenCV's imdecode.
#include <string>

#include "lvdot/core/types.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// A compressedDepth message: `format` "16UC1; compressedDepth png" (units of `depth_scale`
// metres) or "32FC1; compressedDepth png" (inverse depth quantised with the two parameters
// of its 12-byte header), the header before the PNG. Throws ConversionError naming `topic`
// for another format, a short header or data that does not decode.
DepthFrame toDepthFrame(const msg::CompressedImage& image, const std::string& topic,
                        double depth_scale = kDefaultDepthScale);

// A `…/compressed` color message (jpeg or png, as image_transport writes `format`, e.g.
// "bgr8; jpeg compressed bgr8" or plain "jpeg"), to a CV_8UC3 BGR image. Throws
// ConversionError naming `topic` for data that does not decode to a 3-channel image.
ColorImage toColorImage(const msg::CompressedImage& image, const std::string& topic);

// The writer's side (tests, `lvdot sim`): lossless 16UC1 compressedDepth PNG (millimetres,
// rounded as toDepthImage), and jpeg or png color.
msg::CompressedImage toCompressedDepth(const DepthFrame& frame, const std::string& frame_id);
msg::CompressedImage toCompressedColor(const ColorImage& image, const std::string& frame_id,
                                       const std::string& codec = "jpeg");

}  // namespace lvdot::ros1
