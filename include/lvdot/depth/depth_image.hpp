#pragma once
// Depth images from their wire form (sensor_msgs/Image: encoding, size, row step, bytes)
// to lvdot::DepthFrame (CV_16UC1 units or CV_32FC1 metres, 0 = no return). Bad data is
// rejected here, with a message that names what is wrong, so the detectors only ever see
// well-formed frames.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "lvdot/core/camera.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot {

// Malformed or unsupported depth data, or a frame that does not fit its intrinsics.
class DepthFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Metres per unit of a 16UC1 image: RealSense and most ROS drivers publish millimetres.
inline constexpr double kDefaultDepthScale = 0.001;

// Decodes `16UC1` (units of `depth_scale` metres) or `32FC1` (metres) data of `height`
// rows `step` bytes apart (step ≥ width · bytes per pixel; the padding is skipped).
// `big_endian` data is byte-swapped on little-endian hosts. NaN, ±inf and negative
// depths become 0 (no return). Throws DepthFormatError for an unsupported encoding, a
// non-positive width or height, a step shorter than a row, or fewer than step · height
// bytes. 16UC1 in host byte order whose scale · 65535 is a finite float is kept as it is
// (CV_16UC1, metres_per_unit = the scale as a float: see lvdot/core/depth_pixels.hpp); the
// rest (32FC1, byte-swapped 16UC1, a huge scale) becomes CV_32FC1 metres. `into`, when it is
// height × width of that type (decodedDepthType), is decoded into instead of a new buffer (a
// caller's reused one: fresh memory costs a page fault per 4 kB); nobody else may hold it.
DepthFrame decodeDepth(const std::string& encoding, int width, int height, std::size_t step,
                       const std::uint8_t* data, std::size_t size, bool big_endian, double stamp,
                       double depth_scale = kDefaultDepthScale, cv::Mat into = {});

// The cv::Mat type decodeDepth gives for this encoding, byte order and scale.
int decodedDepthType(const std::string& encoding, bool big_endian,
                     double depth_scale = kDefaultDepthScale);

// Throws DepthFormatError when the frame is neither CV_32FC1 nor CV_16UC1 with a positive
// scale, or its size differs from the camera's (the message gives both sizes), or when the
// camera is not valid.
void checkIntrinsics(const DepthFrame& frame, const PinholeCamera& camera);

}  // namespace lvdot
