#pragma once
// sensor_msgs/CompressedImage (image_transport's `…/compressed` and
// compressed_depth_image_transport's `…/compressedDepth`) ↔ lvdot::DepthFrame and
// lvdot::ColorImage, decoded with OpenCV's imdecode.
#include <cstddef>
#include <string>

#include "lvdot/core/types.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

// The topics image_transport publishes next to a raw image topic T: T + suffix.
inline constexpr char kCompressedSuffix[] = "/compressed";
inline constexpr char kCompressedDepthSuffix[] = "/compressedDepth";
// compressed_depth_image_transport's ConfigHeader before the PNG: int32 compressionFormat
// (INV_DEPTH = 0), float32 depthParam[2] (the 32FC1 quantisation A and B), host order.
inline constexpr std::size_t kCompressedDepthHeaderBytes = 12;

// A compressedDepth message: `format` "16UC1; compressedDepth png" (units of `depth_scale`
// metres) or "32FC1; compressedDepth png" (inverse depth quantised with the two parameters
// of its 12-byte header: z = A / (v - B) for v != 0), the header before the PNG; also the
// older "16UC1; compressedDepth" and a bare "16UC1". 0 (no return) stays 0. Throws
// ConversionError naming `topic` for another format or encoding (RVL included), a short
// header, data that is not a 16-bit grey PNG or does not decode, or a size beyond
// 8192x8192 (checked before decoding).
DepthFrame toDepthFrame(const msg::CompressedImage& image, const std::string& topic,
                        double depth_scale = kDefaultDepthScale);

// A `…/compressed` color message (jpeg or png, as image_transport writes `format`, e.g.
// "bgr8; jpeg compressed bgr8" or plain "jpeg"), to a CV_8UC3 BGR image (grey images are
// replicated; a color encoding without "compressed bgr" held RGB bytes and is swapped, as
// compressed_image_transport's subscriber does). Throws ConversionError naming `topic`
// for a compressedDepth format, data that is neither JPEG nor PNG or does not decode, or
// a size beyond 8192x8192.
ColorImage toColorImage(const msg::CompressedImage& image, const std::string& topic);

// The writer's side (tests, `lvdot sim`): lossless 16UC1 compressedDepth PNG (millimetres,
// rounded as toDepthImage; format "16UC1; compressedDepth png", zero header), and jpeg
// (quality 80, image_transport's default) or png color ("bgr8; <codec> compressed bgr8").
// Throw ConversionError for a wrong image type, a bad stamp or another codec.
msg::CompressedImage toCompressedDepth(const DepthFrame& frame, const std::string& frame_id);
msg::CompressedImage toCompressedColor(const ColorImage& image, const std::string& frame_id,
                                       const std::string& codec = "jpeg");

}  // namespace lvdot::ros1
